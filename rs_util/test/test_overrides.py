"""parse_overrides reads ``key=value`` texts into dotted keys, checked against a schema."""

import dataclasses
import enum

import pytest

from rs_util.config import ConfigError, load_config, parse_overrides


class Scheme(enum.Enum):
    GREEDY = "greedy"
    RANDOM = "random"


@dataclasses.dataclass(frozen=True)
class Exploration:
    scheme: Scheme = Scheme.GREEDY
    epsilon: float = 0.05
    learn: bool = True


@dataclasses.dataclass(frozen=True)
class Settings:
    exploration: Exploration = dataclasses.field(default_factory=Exploration)
    k: int = 10
    use: tuple[str, ...] = ()
    path: str = ""


def test_a_comma_separated_text_and_a_sequence_give_the_same_yaml_values():
    expected = {"k": 50, "exploration.epsilon": 0.1, "use": ["a"], "path": None}
    assert parse_overrides(" k=50, exploration.epsilon = 0.1,use=[a],path=") == expected
    assert parse_overrides(["k=50", "exploration.epsilon=0.1", "use=[a]", "path="]) == expected
    assert parse_overrides(["use=[a, b]"]) == {"use": ["a", "b"]}


def test_no_overrides_are_an_empty_mapping():
    assert parse_overrides("") == {} and parse_overrides([], Settings) == {}


def test_the_values_stay_as_yaml_reads_them_for_load_config():
    overrides = parse_overrides(
        "exploration.scheme=random,learn=false", Settings, bare=["exploration"]
    )
    assert overrides == {"exploration.scheme": "random", "exploration.learn": False}
    assert load_config(Settings, overrides).exploration == Exploration(Scheme.RANDOM, learn=False)


def test_a_bare_sections_key_gets_the_sections_name_and_others_keep_theirs():
    overrides = parse_overrides("epsilon=0.2,k=3", Settings(), bare=["exploration"])
    assert overrides == {"exploration.epsilon": 0.2, "k": 3}


def test_a_text_without_an_equals_sign_is_named_with_where_it_came_from():
    with pytest.raises(ConfigError, match=r"^symbolic override: 'epsilon' is not key=value$"):
        parse_overrides("k=1,epsilon", where="symbolic override")


def test_an_empty_key_is_refused():
    with pytest.raises(ConfigError, match=r"--set: '=0.1' has no key before '='"):
        parse_overrides(["=0.1"], Settings, where="--set")


def test_an_unknown_key_is_refused_with_the_known_ones():
    with pytest.raises(ConfigError, match=r"unknown key 'speed' \(known: exploration.scheme, "):
        parse_overrides("speed=1", Settings)
    with pytest.raises(ConfigError, match=r"unknown key 'speed'.*; exploration keys may be"):
        parse_overrides("speed=1", Settings, bare=["exploration"])


def test_an_unknown_key_in_a_section_is_refused_with_the_sections_keys():
    known = "exploration.scheme, exploration.epsilon, exploration.learn"
    with pytest.raises(ConfigError, match=rf"unknown key 'exploration.speed' \(known: {known}\)$"):
        parse_overrides("exploration.speed=1", Settings)


def test_a_section_is_not_a_setting():
    with pytest.raises(ConfigError, match="unknown key 'exploration'"):
        parse_overrides("exploration=1", Settings)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("k=2.5", r"'k' must be an integer, got 2\.5"),
        ("k=ten", r"'k' must be an integer, got 'ten'"),
        ("exploration.epsilon=x", r"'exploration.epsilon' must be a number, got 'x'"),
        ("exploration.learn=maybe", r"'exploration.learn' must be true or false, got 'maybe'"),
        (
            "exploration.scheme=best",
            r"'exploration.scheme' is 'best', expected one of greedy, random",
        ),
        ("use=a", r"'use' must be a list, got 'a'"),
        ("path=[1]", r"'path' must be a string, got \[1\]"),
    ],
)
def test_a_value_of_the_wrong_type_names_its_key_value_and_what_is_allowed(text, message):
    with pytest.raises(ConfigError, match=f"^method: {message}$"):
        parse_overrides(text, Settings, where="method")


def test_a_key_given_twice_is_refused_with_both_values():
    with pytest.raises(ConfigError, match=r"'k' is given twice \(1, then 2\)"):
        parse_overrides("k=1,k=2")
    with pytest.raises(
        ConfigError, match=r"'exploration.epsilon' is given twice \(0.1, then 0.2\)"
    ):
        parse_overrides("epsilon=0.1,exploration.epsilon=0.2", Settings, bare=["exploration"])


def test_without_a_schema_any_key_is_kept():
    assert parse_overrides("camera.shadows=true") == {"camera.shadows": True}
