"""Frames of any shape, dtype and NaN pattern, camera messages of any size and encoding:
surfaces, or one `ValueError` (`FrameError` for messages) naming what is wrong, never
another exception or a crash.

Properties over generated inputs (Hypothesis, 1,000 examples each: see conftest.py):
depth and colour arrays of any shape and dtype, depth full of NaN, infinity, zeros and
extremes; intrinsics and camera poses of any value; sensor_msgs/Image and CameraInfo
messages whose sizes, steps, data lengths and encodings disagree.

Frames that reach the C++ core are at least CORE_MIN_SIDE pixels high and wide: the core
ends the process (a segmentation fault) on smaller frames, which its own fuzzing covers;
the Python checks before it are tested on every shape.
"""

import numpy as np
from hypothesis import assume, given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from sensor_msgs.msg import CameraInfo, Image

from rs_symbol_grounding.messages import FrameError, frame_from_images, homogeneous
from rs_symbol_grounding.perception import FEATURE_NAMES, extract_features

CORE_MIN_SIDE = 9
"""Fewer rows, or fewer columns with depth that varies, end the process in the core."""
DEPTHS = np.array([np.nan, np.inf, -np.inf, 0.0, -1.0, 0.3, 1.5, 2.0, 3.0, 1e30], np.float32)
DTYPES = st.sampled_from([np.float32, np.float64, np.uint8, np.uint16, np.int32, np.bool_])


@st.composite
def frames(draw):
    """A depth and a colour array: mostly what the core takes, sometimes any other shape
    or dtype (which the wrapper refuses before the core)."""
    height = draw(st.integers(CORE_MIN_SIDE, 32))
    width = draw(st.integers(CORE_MIN_SIDE, 32))
    pattern = draw(hnp.arrays(np.intp, (height, width), elements=st.integers(0, len(DEPTHS) - 1)))
    depth = DEPTHS[pattern]
    if draw(st.booleans()):  # a plausible scene: a patch at one depth
        top, left = draw(st.integers(0, height - 1)), draw(st.integers(0, width - 1))
        depth[top:, left:] = draw(st.sampled_from([0.8, 1.5, 2.5]))
    rgb = np.full((height, width, 3), draw(st.integers(0, 255)), np.uint8)
    change = draw(st.integers(0, 5))
    if change == 1:
        with np.errstate(invalid="ignore"):  # NaN as an integer: what a driver might send
            depth = depth.astype(draw(DTYPES))
    elif change == 2:
        rgb = rgb.astype(draw(DTYPES))
    elif change == 3:
        shape = tuple(draw(st.lists(st.integers(0, 6), max_size=4)))
        depth, rgb = (
            draw(st.sampled_from([depth, np.zeros(shape, np.float32)])),
            draw(st.sampled_from([rgb, np.zeros(shape, np.uint8)])),
        )
    elif change == 4:
        rgb = rgb[: draw(st.integers(0, height)), : draw(st.integers(0, width))]
    return depth, rgb


def _reaches_core_below_its_minimum(depth, rgb) -> bool:
    depth, rgb = np.asarray(depth), np.asarray(rgb)
    return (
        depth.ndim == 2
        and depth.dtype == np.float32
        and rgb.dtype == np.uint8
        and rgb.shape == (*depth.shape, 3)
        and min(depth.shape) < CORE_MIN_SIDE
    )


NUMBERS = st.sampled_from([525.0, 1.0, 0.0, -1.0, 1e-30, 1e30, float("nan"), float("inf")])


@given(frames(), st.tuples(NUMBERS, NUMBERS, NUMBERS, NUMBERS) | st.lists(NUMBERS, max_size=5))
def test_any_frame_and_intrinsics_give_features_or_one_value_error(frame, intrinsics):
    depth, rgb = frame
    assume(not _reaches_core_below_its_minimum(depth, rgb))
    try:
        features = extract_features(depth, rgb, intrinsics)
    except ValueError as error:
        assert str(error) and "\n" not in str(error)
    else:
        assert features.shape[1:] == (len(FEATURE_NAMES),) and features.dtype == np.float32
        assert np.isfinite(features).all()
        assert len(intrinsics) == 4 and np.isfinite(intrinsics).all()  # else refused


ROTATIONS = st.sampled_from(
    [
        (0, 0, 0, 1),
        (0.5, 0.5, 0.5, 0.5),
        (0, 0, 0, 0),
        (np.nan, 0, 0, 1),
        (1e200, 1e200, 0, 0),
        (1e-7, 0, 0, 0),
    ]
)


@given(
    frames(),
    st.tuples(NUMBERS, NUMBERS, NUMBERS),
    ROTATIONS,
    st.sampled_from([None, (3, 3), (4, 4)]),
)
def test_any_camera_pose_gives_features_or_one_value_error(frame, translation, rotation, shape):
    depth, rgb = frame
    assume(not _reaches_core_below_its_minimum(depth, rgb))
    try:
        with np.errstate(invalid="ignore"):  # 0 x infinity: a pose of NaN
            pose = (
                homogeneous(translation, rotation)
                if shape is None
                else np.eye(*shape[:1]) * translation[0]
            )
        features = extract_features(depth, rgb, (525.0, 525.0, 4.0, 4.0), camera_pose=pose)
    except ValueError as error:
        assert str(error) and "\n" not in str(error)
    else:
        assert np.isfinite(features).all()


ENCODINGS = st.sampled_from(
    ["rgb8", "bgr8", "rgba8", "BGRA8", "mono8", "16UC1", "32FC1", "mono16", "", "ü"]
)


@st.composite
def images(draw, height: int, width: int):
    encoding = draw(ENCODINGS)
    step = draw(st.sampled_from([0, 1, width, width * 2, width * 3, width * 4, width * 5]))
    size = draw(st.sampled_from([0, height * step, height * step + 3, max(height * step - 1, 0)]))
    data = bytes(draw(st.binary(min_size=min(size, 16), max_size=min(size, 16)))) * (size // 16 + 1)
    return Image(
        height=height,
        width=width,
        encoding=encoding,
        is_bigendian=draw(st.booleans()),
        step=step,
        data=data[:size],
    )


@given(st.data(), st.integers(0, 12), st.integers(0, 12))
def test_any_image_messages_give_a_frame_or_one_frame_error(data, height, width):
    rgb = data.draw(images(height, width))
    depth = data.draw(images(data.draw(st.sampled_from([height, height + 1])), width))
    info = CameraInfo(
        height=data.draw(st.sampled_from([0, height, height + 1])),
        width=data.draw(st.sampled_from([0, width])),
        K=data.draw(
            st.sampled_from([[525.0, 0, 4, 0, 525.0, 4, 0, 0, 1], [0.0] * 9, [float("nan")] * 9])
        ),
    )
    try:
        frame = frame_from_images(rgb, depth, info)
    except FrameError as error:
        assert str(error) and "\n" not in str(error)
    else:
        assert frame.rgb.shape == (height, width, 3) and frame.depth.shape == (height, width)
        assert frame.rgb.dtype == np.uint8 and frame.depth.dtype == np.float32
