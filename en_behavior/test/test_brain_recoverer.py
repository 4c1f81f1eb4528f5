"""The brain's recoverer: the method ``~recoverer`` names, its preset under the overrides,
and what its plug-in observes where the parameters name nothing."""

import pytest

from en_behavior.brain_recoverer import make_brain_recoverer
from en_behavior.config import load_config
from rs_behavior_recovery.non_symbolic.config import ValueRule
from rs_behavior_recovery.symbolic.calibrated_recoverer import CalibratedRecoverer
from rs_behavior_recovery.symbolic.config import SymbolicLearner
from rs_util.config import ConfigError


def brain(**parameters):
    return make_brain_recoverer(load_config(parameters))


def test_the_default_is_the_ground_truth_recoverer_reading_the_failure_and_the_symbols():
    built = brain()
    assert type(built.recoverer).__name__ == "GroundTruthRecoverer"
    assert [s.topic for s in built.config.perception_sources] == ["failure", "symbols"]
    assert built.config.observation_key == "symbols"
    assert "recoverer.exploration.epsilon = 0.05" in built.settings_lines()


def test_a_method_names_the_preset_and_the_recoverer_config_overrides_it():
    built = brain(recoverer="symbolic/calibrated", recoverer_config={"min_tries": 5})
    assert isinstance(built.recoverer, CalibratedRecoverer)
    assert built.settings.learner is SymbolicLearner.CALIBRATED
    assert built.settings.representations == "representations_calibrated.yaml"
    assert built.settings.min_tries == 5


def test_exploration_parameters_override_the_preset_s_exploration_key_by_key():
    built = brain(recoverer="ground_truth/naive25", exploration={"n": 10})
    exploration = built.settings.exploration
    assert (exploration.scheme.value, exploration.n) == ("naive", 10)


def test_without_a_preset_the_non_symbolic_robot_runs_objects_on_the_camera_images():
    built = brain(recoverer="non_symbolic")
    assert built.settings.rule is ValueRule.OBJECTS
    assert built.config.observation_key == "colour+depth"
    assert [(s.topic, s.key) for s in built.config.perception_sources] == [
        ("failure", "failure"),
        ("camera/rgb/image_raw", "colour"),
        ("camera/depth/image_raw", "depth"),
    ]
    assert brain(recoverer="non_symbolic/dynamic").settings.rule is ValueRule.NEIGHBOURS


def test_perception_and_observation_key_parameters_win_over_the_plug_in_s():
    topics = [{"topic": "failure", "type": "rs_msgs/FailureEvent", "key": "failure"}]
    built = brain(recoverer="non_symbolic", perception=topics, observation_key="depth")
    assert [s.topic for s in built.config.perception_sources] == ["failure"]
    assert built.config.observation_key == "depth"


@pytest.mark.parametrize(
    "method, words",
    [
        ("wizard", "unknown recoverer 'wizard'"),
        ("oracle/ie", "unknown recoverer 'oracle'"),
        ("no_such_module:PLUGIN", "cannot import module 'no_such_module'"),
        ("rs_behavior_recovery.registry:BUILTIN", "not a RecovererPlugin"),
        ("symbolic/greedy", "unknown symbolic preset 'greedy'"),
        ("symbolic/dynamic+sp", "what an experiment hands the recoverer"),
        ("symbolic/dynamic,epsilom=0.1", "unknown key 'epsilom'"),
    ],
)
def test_a_bad_method_is_one_value_error_naming_it(method, words):
    with pytest.raises(ValueError, match=words):
        brain(recoverer=method)


def test_a_bad_override_of_the_preset_is_a_config_error():
    with pytest.raises(ConfigError, match="learner"):
        brain(recoverer="symbolic/calibrated", recoverer_config={"epsilon": 0.1})
