"""load_config builds typed configs from defaults, nested or dotted keys, and YAML files."""

import dataclasses
import enum

import pytest
from rs_util.config import ConfigError, load_config, to_dict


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
