"""The dataset world's parameters: the defaults, the launch files' values, bad values."""

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from rs_exp.dataset_world_config import ConfigError, DatasetWorldConfig, flatten, load_config

ROOT = Path(__file__).resolve().parents[2]
LAUNCHES = [
    ROOT / "rs_exp" / "launch" / "replay_perception.launch",
    *sorted((ROOT / "tests").glob("*/*.test")),
]


def test_the_defaults_are_the_nodes_parameters_of_before():
    assert flatten(DatasetWorldConfig()) == {
        "dataset": "data/dataset",
        "wait_for_dataset": 0.0,
        "scenario": "scenario1",
        "seed": 1,
        "attempts": 40,
        "speed": 50.0,
        "clock_rate": 250.0,
        "approach": 2.0,
        "settle": 0.05,
        "truth_symbols": True,
        "perception_timeout": 5.0,
        "truth_subscribers": 0,
        "subscriber_timeout": 30.0,
        "move_base": "move_base",
        "journal": "",
    }
    assert load_config() == load_config({}) == DatasetWorldConfig()


def test_every_launch_file_sets_known_parameters_of_the_right_type():
    worlds = [params for path in LAUNCHES for params in _dataset_worlds(path)]
    assert len(worlds) >= 4  # replay_perception, replay_symbolic and two brain tests
    for params in worlds:
        config = load_config(params)
        assert {key: getattr(config, key) for key in params} == params


@pytest.mark.parametrize(
    "values, message",
    [
        ({"datasets": "x"}, r"unknown key 'datasets'"),
        ({"seed": 1.5}, r"'seed' must be an integer, got 1\.5"),
        ({"truth_symbols": "yes"}, r"'truth_symbols' must be true or false"),
        ({"speed": "fast"}, r"'speed' must be a number, got 'fast'"),
        ({"approach": -1.0}, r"'approach' must be finite and not negative"),
        ({"clock_rate": 0}, r"'clock_rate' must be positive, not 0"),
        ({"settle": float("inf")}, r"'settle' must be finite"),
    ],
)
def test_a_bad_parameter_is_refused_naming_the_node_and_its_key(values, message):
    with pytest.raises(ConfigError, match=f"^dataset_world: .*{message}"):
        load_config(values)


def _dataset_worlds(path):
    """The private parameters of each dataset_world node of a launch file, typed as
    roslaunch types a ``value`` (integer, number, boolean, else text), ``$(arg)`` resolved."""
    root = ET.parse(path).getroot()
    args = {arg.get("name"): arg.get("default", arg.get("value")) for arg in root.iter("arg")}
    for node in root.iter("node"):
        if node.get("pkg") == "rs_exp" and node.get("type") == "dataset_world":
            yield {
                param.get("name"): _typed(
                    re.sub(r"\$\(arg (\w+)\)", _arg(args), param.get("value"))
                )
                for param in node.findall("param")
            }


def _arg(args):
    return lambda match: args[match[1]]


def _typed(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text.lower(), text)
