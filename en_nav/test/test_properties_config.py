"""Any parameter mapping for move_base: a NavConfig, or one ConfigError naming the key.

Property over generated inputs (Hypothesis, 1,000 examples: see conftest.py): one known or
unknown dotted key (``sensor_sync`` and the rest) set to a value of any type, NaN and
infinities included."""

from hypothesis import given
from hypothesis import strategies as st

from en_nav.config import NavConfig, load_config
from rs_util.config import ConfigError, flatten

KEYS = sorted(flatten(NavConfig()))
VALUES = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.floats(),
    st.text(max_size=12),
    st.lists(st.floats(), max_size=3),
)


@given(st.one_of(st.sampled_from(KEYS), st.text(max_size=12)), VALUES)
def test_any_parameter_gives_a_config_or_one_error_naming_the_key(key, value):
    try:
        config = load_config({key: value})
    except ConfigError as error:
        text = str(error)
        assert text.startswith("move_base: ") and "\n" not in text
        if key in KEYS:  # a known key with a bad value: the key is named
            assert key in text, text
        return
    assert isinstance(config, NavConfig)
    assert config.sensor_sync >= 0 and config.sensor_sync < float("inf")
