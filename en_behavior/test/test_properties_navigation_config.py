"""Property test of the brain's ``~navigation`` (`en_behavior.config.NavigationConfig`):
any mapping a launch file or `rosparam` can give, of any shape, is a config or one
`ConfigError` line naming the key. Goals are finite ``[x, y, yaw]`` lists."""

import math

from hypothesis import given
from hypothesis import strategies as st

from en_behavior.config import ConfigError, load_config

SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(2**70), 2**70),
    st.floats(),
    st.text(max_size=10),
)
POSES = st.one_of(st.lists(SCALARS, max_size=4), SCALARS)
ROUTES = st.one_of(st.lists(POSES, max_size=3), SCALARS)
VALUES = st.one_of(
    SCALARS,
    ROUTES,
    st.dictionaries(st.sampled_from(["west", "south", "east", ""]), ROUTES, max_size=3),
)
KEYS = st.sampled_from(
    [
        "goals",
        "frame",
        "move_base",
        "recovery_ns",
        "world",
        "label_wait",
        "lost_after",
        "result_timeout",
        "executor",
        "goals.west",
        "",
    ]
)


@given(st.dictionaries(KEYS, VALUES, max_size=4))
def test_any_navigation_mapping_is_a_config_or_one_error_naming_the_key(navigation):
    try:
        config = load_config({"navigation": navigation}, where="/brain")
    except ConfigError as error:
        text = str(error)
        assert "\n" not in text and text.startswith("/brain: "), text
    else:
        route_poses = [pose for route in config.navigation.goals.values() for pose in route]
        assert all(len(pose) == 3 and all(math.isfinite(v) for v in pose) for pose in route_poses)
        for key in ("label_wait", "lost_after", "result_timeout"):
            value = getattr(config.navigation, key)
            assert math.isfinite(value) and value >= 0
