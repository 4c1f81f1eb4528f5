"""load_config builds typed configs from defaults, nested or dotted keys, and YAML files."""

import dataclasses
import enum

import pytest

from rs_util.config import ConfigError, dotted_keys, flatten, load_config, merge, to_dict


class Mode(enum.Enum):
    FAST = "fast"
    SLOW = "slow"


@dataclasses.dataclass(frozen=True)
class Inner:
    rate: float = 0.5
    mode: Mode = Mode.FAST


@dataclasses.dataclass(frozen=True)
class Outer:
    inner: Inner = dataclasses.field(default_factory=Inner)
    count: int = 3


def test_defaults_come_from_the_schema():
    assert load_config(Outer) == Outer()


def test_nested_and_dotted_keys_override_the_same_field():
    assert load_config(Outer, {"inner": {"rate": 1}}).inner.rate == 1.0
    assert load_config(Outer, {"inner.mode": "slow"}).inner.mode is Mode.SLOW


def test_a_yaml_file_is_read_and_named_in_errors(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("inner:\n  mode: medium\n")
    with pytest.raises(ConfigError, match=r"c\.yaml.*inner\.mode"):
        load_config(Outer, path)


def test_unknown_keys_and_wrong_types_are_errors():
    with pytest.raises(ConfigError, match="inner.speed"):
        load_config(Outer, {"inner": {"speed": 1}})
    with pytest.raises(ConfigError, match="count"):
        load_config(Outer, {"count": 2.5})


def test_to_dict_gives_plain_values():
    assert to_dict(Outer()) == {"inner": {"rate": 0.5, "mode": "fast"}, "count": 3}


@dataclasses.dataclass(frozen=True)
class Camera:
    link: str = "top"
    size: tuple[int, int] = (640, 480)


@dataclasses.dataclass(frozen=True)
class Robot:
    top: Camera = dataclasses.field(default_factory=Camera)
    lower: Camera = dataclasses.field(default_factory=lambda: Camera(link="lower"))
    speeds: tuple[float, ...] = (0.5,)


def test_a_section_keeps_the_defaults_of_its_parent_not_of_its_class():
    robot = load_config(Robot, {"lower.size": [320, 240]})
    assert robot.lower == Camera(link="lower", size=(320, 240))


def test_merge_applies_sources_in_turn_onto_an_instance():
    robot = merge(merge(Robot(), {"top": {"link": "head"}}), {"speeds": [0.2, 0.4]})
    assert (robot.top.link, robot.speeds) == ("head", (0.2, 0.4))


def test_tuples_are_checked_for_length_and_type():
    with pytest.raises(ConfigError, match="lower.size.*2 values"):
        load_config(Robot, {"lower.size": [1, 2, 3]})
    with pytest.raises(ConfigError, match="top.size.*integer"):
        load_config(Robot, {"top.size": [1.5, 2]})
    with pytest.raises(ConfigError, match="speeds.*list"):
        load_config(Robot, {"speeds": 0.5})


def test_a_check_can_refuse_a_value_by_its_key():
    def positive(key, value):
        if isinstance(value, tuple) and min(value) <= 0:
            raise ValueError("must be positive")

    with pytest.raises(ConfigError, match="'speeds' must be positive"):
        load_config(Robot, {"speeds": [0.1, -1.0]}, check=positive)


def test_nan_is_not_a_number_for_a_setting():
    with pytest.raises(ConfigError, match="inner.rate"):
        load_config(Outer, {"inner.rate": float("nan")})


def test_flatten_lists_every_setting_by_its_dotted_key():
    assert flatten(Outer()) == {"inner.rate": 0.5, "inner.mode": "fast", "count": 3}


def test_nested_settings_read_as_dotted_keys_load_as_the_same_config():
    nested = {"inner": {"rate": 2.0, "mode": "slow"}, "count": 4}
    assert dotted_keys(nested) == {"inner.rate": 2.0, "inner.mode": "slow", "count": 4}
    assert load_config(Outer, dotted_keys(nested)) == load_config(Outer, nested)
    assert dotted_keys({"sim": {"camera": {"fps": 5}}}, "rita.") == {"rita.sim.camera.fps": 5}
    assert dotted_keys({"exploration": {}}) == {"exploration": {}}


def test_flatten_masks_a_password_in_a_url_it_lists():
    @dataclasses.dataclass(frozen=True)
    class Store:
        url: str = "postgresql://rs:s3cret@db:5432/rs"
        name: str = "plain"

    assert flatten(Store()) == {"url": "postgresql://rs:***@db:5432/rs", "name": "plain"}
