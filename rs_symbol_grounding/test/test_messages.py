"""Camera messages into perception's arrays: what drivers publish, and what is refused."""

import math
import threading
import time

import numpy as np
import pytest
from geometry_msgs.msg import Transform
from sensor_msgs.msg import CameraInfo, Image, PointCloud2, PointField

from rs_symbol_grounding.messages import (
    FrameError,
    frame_from_cloud,
    frame_from_images,
    transform_matrix,
)
from rs_symbol_grounding.node import MAX_WORKERS, InOrder, LatestFrame, read_config

H, W = 6, 8


def info(width=W, height=H, fx=5.0):
    return CameraInfo(width=width, height=height, K=[fx, 0, 4, 0, fx, 3, 0, 0, 1])


def rgb_msg(rgb, encoding="rgb8"):
    data = rgb[:, :, ::-1] if encoding == "bgr8" else rgb
    return Image(
        height=rgb.shape[0],
        width=rgb.shape[1],
        encoding=encoding,
        step=rgb.shape[1] * 3,
        data=np.ascontiguousarray(data).tobytes(),
    )


def depth_msg(depth_m, encoding="16UC1"):
    if encoding == "16UC1":
        mm = np.nan_to_num(depth_m * 1000.0).astype("<u2")
        return Image(
            height=mm.shape[0],
            width=mm.shape[1],
            encoding="16UC1",
            step=mm.shape[1] * 2,
            data=mm.tobytes(),
        )
    values = depth_m.astype("<f4")
    return Image(
        height=values.shape[0],
        width=values.shape[1],
        encoding=encoding,
        step=values.shape[1] * 4,
        data=values.tobytes(),
    )


def cloud_msg(xyz, rgb, fields=("x", "y", "z", "rgb"), height=None):
    h, w = xyz.shape[:2]
    points = np.zeros(
        (h, w), dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("pad", "<f4"), ("rgb", "<u4")]
    )
    points["x"], points["y"], points["z"] = xyz[..., 0], xyz[..., 1], xyz[..., 2]
    rgb = rgb.astype(np.uint32)
    points["rgb"] = (rgb[..., 0] << 16) | (rgb[..., 1] << 8) | rgb[..., 2]
    offsets = {"x": 0, "y": 4, "z": 8, "rgb": 16}
    return PointCloud2(
        height=h if height is None else height,
        width=w if height is None else h * w,
        fields=[
            PointField(name=n, offset=offsets[n], datatype=PointField.FLOAT32, count=1)
            for n in fields
        ],
        is_bigendian=False,
        point_step=20,
        row_step=20 * (w if height is None else h * w),
        data=points.tobytes(),
        is_dense=False,
    )


@pytest.fixture
def scene():
    rng = np.random.default_rng(3)
    rgb = rng.integers(0, 256, size=(H, W, 3), dtype=np.uint8)
    depth = rng.uniform(0.6, 3.0, size=(H, W)).astype(np.float32).round(3)
    depth[0, 0] = np.nan
    return rgb, depth


def test_images_become_rgb_and_metres_with_nan_where_there_is_no_return(scene):
    rgb, depth = scene
    for colour in ("rgb8", "bgr8"):
        for encoding in ("16UC1", "32FC1"):
            frame = frame_from_images(rgb_msg(rgb, colour), depth_msg(depth, encoding), info())
            np.testing.assert_array_equal(frame.rgb, rgb)
            assert frame.depth.dtype == np.float32 and math.isnan(frame.depth[0, 0])
            np.testing.assert_allclose(frame.depth[1:], depth[1:], atol=6e-4)
            assert (frame.intrinsics.fx, frame.intrinsics.cx) == (5.0, 4.0)


def test_an_organised_cloud_gives_its_z_as_depth_and_its_packed_colour(scene):
    rgb, depth = scene
    v, u = np.mgrid[0:H, 0:W]
    xyz = np.stack([(u - 4) * depth / 5.0, (v - 3) * depth / 5.0, depth], axis=-1)
    frame = frame_from_cloud(cloud_msg(xyz, rgb), info())
    np.testing.assert_array_equal(frame.rgb, rgb)
    np.testing.assert_array_equal(np.isnan(frame.depth), np.isnan(depth))
    np.testing.assert_allclose(frame.depth[1:], depth[1:])


@pytest.mark.parametrize(
    "make, words",
    [
        (lambda s: (rgb_msg(s[0], "mono8"), depth_msg(s[1]), info()), "encoding 'mono8'"),
        (lambda s: (rgb_msg(s[0]), depth_msg(s[1], "8UC1"), info()), "encoding '8UC1'"),
        (lambda s: (rgb_msg(s[0][:, :4]), depth_msg(s[1]), info()), "4x6 but depth image is 8x6"),
        (
            lambda s: (
                rgb_msg(s[0]),
                depth_msg(np.full((H, W), np.nan, np.float32), "32FC1"),
                info(),
            ),
            "no valid pixel",
        ),
        (
            lambda s: (rgb_msg(s[0]), depth_msg(s[1]), info(width=640, height=480)),
            "640x480 images but the frame is 8x6",
        ),
        (lambda s: (rgb_msg(s[0]), depth_msg(s[1]), info(fx=0.0)), "no calibration"),
    ],
)
def test_bad_images_are_refused_naming_the_problem(scene, make, words):
    with pytest.raises(FrameError, match=words.replace("(", r"\(")):
        frame_from_images(*make(scene))


def test_truncated_image_data_is_refused(scene):
    message = rgb_msg(scene[0])
    message.data = message.data[:-10]
    with pytest.raises(FrameError, match="bytes of data"):
        frame_from_images(message, depth_msg(scene[1]), info())


def test_bad_clouds_are_refused_naming_the_problem(scene):
    rgb, depth = scene
    xyz = np.stack([depth, depth, depth], axis=-1)
    empty = cloud_msg(xyz[:0], rgb[:0])
    with pytest.raises(FrameError, match="empty"):
        frame_from_cloud(empty, info())
    with pytest.raises(FrameError, match="all NaN"):
        frame_from_cloud(cloud_msg(np.full_like(xyz, np.nan), rgb), info())
    with pytest.raises(FrameError, match="no field rgb"):
        frame_from_cloud(cloud_msg(xyz, rgb, fields=("x", "y", "z")), info())
    with pytest.raises(FrameError, match="not organised"):
        frame_from_cloud(cloud_msg(xyz, rgb, height=1), info())


def test_a_bad_cloud_is_named_before_a_missing_camera_info(scene):
    rgb, depth = scene
    xyz = np.stack([depth, depth, depth], axis=-1)
    with pytest.raises(FrameError, match="empty"):
        frame_from_cloud(cloud_msg(xyz[:0], rgb[:0]), None)
    with pytest.raises(FrameError, match="no camera info received yet"):
        frame_from_cloud(cloud_msg(xyz, rgb), None)


def test_the_mailbox_keeps_only_the_newest_frame_and_counts_the_dropped():
    box = LatestFrame()
    for n in range(5):
        box.put(n)
    assert box.take(timeout=0.0) == 4 and box.dropped == 4
    assert box.take(timeout=0.01) is None
    threading.Timer(0.05, box.put, args=("late",)).start()
    assert box.take(timeout=2.0) == "late"


def test_a_mailbox_of_several_slots_gives_every_frame_in_order_until_it_is_full():
    box = LatestFrame(capacity=3)
    for n in range(3):
        box.put(n)
    assert [box.take(timeout=0.0) for _ in range(3)] == [0, 1, 2] and box.dropped == 0
    for n in range(5):
        box.put(n)
    assert [box.take(timeout=0.0) for _ in range(3)] == [2, 3, 4] and box.dropped == 2
    assert box.take(timeout=0.01) is None


def test_workers_finish_the_items_in_the_order_they_were_taken():
    box = LatestFrame(capacity=100)
    for n in range(40):
        box.put(n)
    order, finished = InOrder(box), []

    def work():
        while (taken := order.take(timeout=0.0)) is not None:
            ticket, item = taken
            time.sleep(0.001 * ((item * 7) % 5))  # later items often done first
            with order.turn(ticket):
                finished.append(item)

    workers = [threading.Thread(target=work) for _ in range(4)]
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join(10.0)
    assert finished == list(range(40))


def test_a_transform_becomes_the_matrix_of_its_rotation_and_translation():
    t = Transform()
    t.translation.x, t.translation.y, t.translation.z = 1.0, 2.0, 3.0
    t.rotation.z, t.rotation.w = math.sin(math.pi / 4), math.cos(math.pi / 4)  # 90 deg yaw
    m = transform_matrix(t)
    np.testing.assert_allclose(m @ [1, 0, 0, 1], [1, 3, 3, 1], atol=1e-12)
    t.rotation.w = t.rotation.z = 0.0
    with pytest.raises(FrameError, match="invalid rotation"):
        transform_matrix(t)


def test_workers_are_one_by_default_and_a_count_out_of_range_is_refused_naming_it():
    assert read_config({}, "/symbol_perception").workers == 1
    assert read_config({"workers": 2}, "/symbol_perception").workers == 2
    for bad in (0, -1, MAX_WORKERS + 1):
        with pytest.raises(ValueError, match=f"workers.*must be 1 to {MAX_WORKERS}"):
            read_config({"workers": bad}, "/symbol_perception")
