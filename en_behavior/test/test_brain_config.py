"""The brain's typed configuration and its validation."""

import pytest

from en_behavior.config import ConfigError, flatten, load_config
from en_behavior.reward import TimingOrigin


def test_the_defaults_are_the_thesis_experiment():
    config = load_config()
    assert (config.recoverer, config.rate, config.attempts) == ("ground_truth", 10.0, 0)
    assert config.task.behaviour == "enter_room"
    assert (config.task.recoveries, config.task.alternatives) == (
        ["push", "ask"],
        ["alternative_route"],
    )
    assert (config.perception, config.observation_key) == ([], "")  # the recoverer's
    assert config.timing_origin is TimingOrigin.FAILURE


def test_nested_and_dotted_keys_override_the_defaults_as_ros_parameters_do():
    config = load_config({"rate": 50, "task.entrances": [2], "exploration": {"scheme": "naive"}})
    assert (config.rate, config.task.entrances) == (50.0, [2])
    assert config.recoverer_overrides() == {"exploration": {"scheme": "naive"}}


@pytest.mark.parametrize(
    "source, complaint",
    [
        ({"rate": 0}, "rate must be positive"),
        ({"attempts": -3}, "attempts"),
        ({"rat": 10}, "unknown key 'rat'"),
        ({"task": {"entrances": []}}, "task.entrances must not be empty"),
        ({"task": {"recoveries": "push"}}, "task.recoveries must be a list"),
        ({"timing_origin": "lunch"}, "expected one of failure, start"),
        ({"perception": [{"topic": "symbols"}]}, "perception\\[0\\]"),
        ({"perception": [{"topic": "s", "type": "Symbols", "key": "s"}]}, "not package/Message"),
        ({"navigation": {"executor": "topics"}}, "unknown key 'navigation.executor'"),
        ({"navigation": {"lost_after": -1.0}}, "navigation.lost_after must be finite"),
        ({"navigation": {"result_timeout": float("inf")}}, "navigation.result_timeout must be"),
        ({"navigation": {"goals": {"west": [[1.0, 2.0]]}}}, "navigation.goals.west: each goal"),
    ],
)
def test_a_bad_value_is_refused_with_the_key_named(source, complaint):
    with pytest.raises(ConfigError, match=complaint):
        load_config(source)


def test_every_value_is_listed_for_the_log_under_its_dotted_key():
    keys = flatten(load_config({"exploration": {"epsilon": 0.1}}))
    assert keys["exploration.epsilon"] == 0.1
    assert keys["task.max_attempts"] == 1
    assert keys["timing_origin"] == "failure"
    assert (keys["navigation.lost_after"], keys["navigation.result_timeout"]) == (5.0, 120.0)
