"""The live demo's configuration: defaults, rita_sim.yaml, validation naming the key."""

from pathlib import Path

import pytest
import yaml

from en_sim.live.config import ConfigError, LiveConfig, flatten, load_config
from rs_util.config import dotted_keys

RITA_SIM_YAML = Path(__file__).resolve().parents[1] / "config" / "rita_sim.yaml"


def test_rita_sim_yaml_lists_every_key_with_its_default():
    values = yaml.safe_load(RITA_SIM_YAML.read_text())
    values.pop("sim")  # the simulator's own overrides
    listed = flatten(load_config(values))
    assert listed == flatten(LiveConfig())
    assert set(dotted_keys(values)) == set(listed)


def test_dotted_and_nested_keys_agree():
    nested = load_config({"drive": {"cruise_speed": 0.4}, "episode": {"seed": 9}})
    dotted = load_config({"drive.cruise_speed": 0.4, "episode.seed": 9})
    assert nested == dotted and nested.drive.cruise_speed == 0.4


@pytest.mark.parametrize(
    "values, key",
    [
        ({"drive.cruise": 1.0}, "drive.cruise"),
        ({"drive.cruise_speed": "fast"}, "drive.cruise_speed"),
        ({"detection.patience": float("nan")}, "detection.patience"),
        ({"episode.seed": 1.5}, "episode.seed"),
        ({"rates.camera_on_failure": 1}, "rates.camera_on_failure"),
        ({"drive.start_back": [1.0]}, "drive.start_back"),
        ({"episode": 3}, "episode"),
    ],
)
def test_a_bad_value_is_rejected_naming_its_key(values, key):
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        load_config(values)
