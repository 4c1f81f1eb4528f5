"""Camera images as the non-symbolic recoverer's observation, offline (no ROS master)."""

import numpy as np
from sensor_msgs.msg import Image

from en_behavior.clock import FakeClock
from en_behavior.failure_handling import FailureHandler, describe_observation
from en_behavior.memory import Memory
from en_behavior.ros_perception import CONVERTERS, camera_image
from rs_behavior_recovery import registry
from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.recoverer import FailureContext
from rs_behavior_recovery.solutions import SOLUTIONS


def images(height=6, width=8):
    colour = np.zeros((height, width, 3), dtype=np.uint8)
    colour[..., 0] = 200
    depth = np.full((height, width), 1.5, dtype=np.float32)
    depth[0, 0] = np.nan
    rgb = Image(height=height, width=width, encoding="rgb8", step=3 * width)
    rgb.data = colour.tobytes()
    metres = Image(height=height, width=width, encoding="32FC1", step=4 * width)
    metres.data = depth.tobytes()
    return colour, depth, rgb, metres


def test_colour_and_depth_images_become_arrays():
    colour, depth, rgb, metres = images()
    assert CONVERTERS["sensor_msgs/Image"] is camera_image
    assert np.array_equal(camera_image(rgb), colour)
    converted = camera_image(metres)
    assert converted.dtype == np.float32
    np.testing.assert_array_equal(converted, depth)  # NaN where NaN


def test_colour_plus_depth_is_one_observation_when_both_are_recent():
    colour, depth, _, _ = images()
    memory = Memory(FakeClock())
    handler = FailureHandler(None, observation_key="colour+depth", max_observation_age=5.0)
    assert handler._observation(memory, 10.0) is None
    memory.add("colour", colour, stamp=9.0)
    assert handler._observation(memory, 10.0) is None  # no depth yet
    memory.add("depth", depth, stamp=3.0)
    assert handler._observation(memory, 10.0) is None  # the depth is too old
    memory.add("depth", depth, stamp=9.5)
    observation = handler._observation(memory, 10.0)
    assert set(observation) == {"colour", "depth"}
    assert describe_observation(observation) == "colour:6x8x3 depth:6x8"
    # ... which the non-symbolic recoverer of the live robot (views) describes and decides on.
    recoverer = registry.create("non_symbolic", method_config("non_symbolic/views"), random_state=1)
    options = [solution.value for solution in SOLUTIONS]
    decision = recoverer.choose(FailureContext("enter_room", options, observation=observation))
    assert decision.solution in options and "a new state 0" in decision.explanation


def test_one_key_is_the_observation_itself():
    memory = Memory(FakeClock())
    memory.add("symbols", ("nothing",), stamp=1.0)
    handler = FailureHandler(None, observation_key="symbols")
    assert handler._observation(memory, 2.0) == ("nothing",)
