"""The object stage (objects.stage: objects) on a ray-cast table with boxes on it."""

from pathlib import Path

import numpy as np
import pytest

from rs_symbol_grounding.config import PerceptionConfig, SurfaceStage, load_config
from rs_symbol_grounding.perception import Intrinsics, segment
from rs_symbol_grounding.recordings import load_labelled_frame

KINECT = Path(__file__).resolve().parents[1] / "config" / "kinect.yaml"
H, W = 480, 640
K = Intrinsics(fx=525.0, fy=525.0, cx=319.5, cy=239.5)
PITCH = np.radians(35.0)  # the camera looks down at the table
HEIGHT = 0.7  # metres above the table top
BOXES = (  # (x_min, x_max, y_min, y_max, height) on the table, metres; y is forward
    (-0.25, -0.05, 1.0, 1.2, 0.15),
    (0.1, 0.25, 0.9, 1.05, 0.25),
)


STACKED = ((-0.15, 0.15, 0.95, 1.2, 0.12), (-0.1, 0.1, 1.0, 1.15, 0.3))
"""A box on a box: the upper one's bottom (0.12 m up) lies on the lower one's top."""


def scene(noise: float = 0.0, seed: int = 0, boxes=BOXES) -> tuple[np.ndarray, np.ndarray]:
    """Depth (float32, metres along the optical axis) and the box each pixel sees (0: the
    table, 1, 2: the boxes), ray-cast from a camera HEIGHT above a table 2 m deep."""
    v, u = np.mgrid[0:H, 0:W]
    optical = np.stack([(u - K.cx) / K.fx, (v - K.cy) / K.fy, np.ones((H, W))], axis=-1)
    # The optical frame (x right, y down, z forward) in the table's (x right, y forward, z up).
    c, s = np.cos(PITCH), np.sin(PITCH)
    rotation = np.array([[1, 0, 0], [0, -s, c], [0, -c, -s]])
    rays = optical @ rotation.T
    origin = np.array([0.0, 0.0, HEIGHT])
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(rays[..., 2] < 0, -HEIGHT / rays[..., 2], np.inf)
        hit = origin + t[..., None] * rays
        t = np.where((abs(hit[..., 0]) < 0.6) & (hit[..., 1] > 0) & (hit[..., 1] < 2.0), t, np.inf)
        which = np.zeros((H, W), dtype=int)
        for k, (x0, x1, y0, y1, top) in enumerate(boxes, start=1):
            near = np.full((H, W), -np.inf)
            far = np.full((H, W), np.inf)
            bottom = boxes[0][4] if k > 1 and boxes is STACKED else 0.0
            for axis, (low, high) in enumerate(((x0, x1), (y0, y1), (bottom, top))):
                a = (low - origin[axis]) / rays[..., axis]
                b = (high - origin[axis]) / rays[..., axis]
                near = np.maximum(near, np.minimum(a, b))
                far = np.minimum(far, np.maximum(a, b))
            box = (near <= far) & (near > 0) & (near < t)
            t = np.where(box, near, t)
            which[box] = k
    depth = np.where(np.isfinite(t), t * optical[..., 2], np.nan)
    depth += np.random.default_rng(seed).normal(0.0, 1.0, depth.shape) * noise * depth**2
    return depth.astype(np.float32), which


RGB = np.full((H, W, 3), 180, np.uint8)
OBJECTS = load_config(KINECT)


GEOMETRY_ONLY = {"objects.colour_chroma": 0.0, "objects.surface_chroma": 0.0}
CELLS_ONLY = GEOMETRY_ONLY | {"objects.concave_deg": 180.0, "objects.surface_concave_deg": 180.0}
"""Neither colour nor a crease parts neighbouring cells or surfaces: distance alone."""


def objects_of(surfaces):
    """{object: set of pixels} of the perceived surfaces."""
    found: dict[int, set[int]] = {}
    for surface in surfaces:
        found.setdefault(surface.object, set()).update(surface.pixels.tolist())
    return found


def iou(a: set[int], b: set[int]) -> float:
    return len(a & b) / len(a | b)


def test_the_simulator_pipeline_stays_the_default_and_knows_no_objects():
    assert PerceptionConfig().objects.stage is SurfaceStage.REGIONS
    depth, _ = scene()
    surfaces = segment(depth, RGB, K, load_config(overrides={"filter.floor_tolerance": 0.0}))
    assert surfaces and all(s.object == -1 for s in surfaces)


@pytest.mark.parametrize("noise", [0.0, 2.85e-3])
def test_the_table_is_removed_and_each_box_is_one_object(noise):
    depth, which = scene(noise)
    surfaces = segment(depth, RGB, K, OBJECTS)
    found = objects_of(surfaces)
    assert -1 not in found and len(found) == 2
    grid = np.zeros((H, W), bool)
    grid[:: OBJECTS.filter.stride, :: OBJECTS.filter.stride] = True
    for k in (1, 2):
        box = set(np.flatnonzero((which == k) & grid & np.isfinite(depth)).tolist())
        assert max(iou(box, pixels) for pixels in found.values()) > 0.8


def test_each_object_keeps_its_faces_as_surfaces_with_its_features():
    depth, _ = scene()
    surfaces = segment(depth, RGB, K, OBJECTS)
    per_object = [sum(s.object == k for s in surfaces) for k in (0, 1)]
    assert min(per_object) >= 2  # a top and a front face at least
    whole = segment(depth, RGB, K, load_config(KINECT, {"objects.object_surfaces": False}))
    assert len(whole) == 2
    assert objects_of(whole) == objects_of(surfaces)


def test_without_support_or_creases_the_table_and_its_boxes_are_one_object():
    depth, _ = scene()
    unsupported = {"objects.support_min_pixels": 10 * H * W}
    # The boxes meet the table in concave creases: those alone part them from it.
    assert len(objects_of(segment(depth, RGB, K, load_config(KINECT, unsupported)))) == 3
    plain = load_config(KINECT, unsupported | CELLS_ONLY)
    found = objects_of(segment(depth, RGB, K, plain))
    assert len(found) == 1
    assert len(next(iter(found.values()))) > 0.9 * np.isfinite(depth[::2, ::2]).sum()


def test_the_concave_crease_parts_a_box_standing_on_a_box():
    depth, which = scene(boxes=STACKED)
    found = objects_of(segment(depth, RGB, K, OBJECTS))
    assert len(found) == 2
    assert_each_box_found(which, found)
    convex_only = load_config(KINECT, CELLS_ONLY)
    assert len(objects_of(segment(depth, RGB, K, convex_only))) == 1


FLUSH = ((-0.2, 0.0, 1.0, 1.2, 0.15), (0.0, 0.2, 1.0, 1.2, 0.15))
"""Two boxes side by side, touching along a flat contact: their tops and fronts are flush."""
COLOURS = np.array([[180, 180, 180], [200, 60, 60], [60, 160, 200]], np.uint8)
"""The table grey, the first box red, the second blue."""


def assert_each_box_found(which, found):
    """Each of the two boxes of ``which`` is one found object (IoU > 0.8 on the stride's grid)."""
    grid = np.zeros((H, W), bool)
    grid[::2, ::2] = True
    for k in (1, 2):
        box = set(np.flatnonzero((which == k) & grid).tolist())
        assert max(iou(box, pixels) for pixels in found.values()) > 0.8


def test_colour_parts_touching_boxes_that_no_distance_or_crease_parts():
    depth, which = scene(boxes=FLUSH)
    rgb = COLOURS[which]
    assert len(objects_of(segment(depth, rgb, K, load_config(KINECT, GEOMETRY_ONLY)))) == 1
    coloured = load_config(KINECT, GEOMETRY_ONLY | {"objects.colour_chroma": 0.1})
    found = objects_of(segment(depth, rgb, K, coloured))
    assert len(found) == 2
    assert_each_box_found(which, found)
    # One colour for both: the colour test parts nothing.
    assert len(objects_of(segment(depth, RGB, K, coloured))) == 1


def test_surfaces_meeting_concavely_part_what_the_cells_joined():
    depth, which = scene(boxes=STACKED)
    cells_only = load_config(KINECT, CELLS_ONLY)
    assert len(objects_of(segment(depth, RGB, K, cells_only))) == 1
    surfaces = load_config(KINECT, CELLS_ONLY | {"objects.surface_concave_deg": 10.0})
    found = objects_of(segment(depth, RGB, K, surfaces))
    assert len(found) == 2
    assert_each_box_found(which, found)
    # Every point of the objects is still in one surface.
    joined = objects_of(segment(depth, RGB, K, cells_only))
    assert set().union(*found.values()) == set().union(*joined.values())


def test_surfaces_of_different_colours_part_what_the_cells_joined():
    depth, which = scene(boxes=STACKED)
    rgb = COLOURS[which]
    assert len(objects_of(segment(depth, rgb, K, load_config(KINECT, CELLS_ONLY)))) == 1
    coloured = load_config(KINECT, CELLS_ONLY | {"objects.surface_chroma": 0.1})
    assert len(objects_of(segment(depth, rgb, K, coloured))) == 2
    assert len(objects_of(segment(depth, RGB, K, coloured))) == 1


def test_a_labelled_pcd_file_becomes_images_and_its_intrinsics(tmp_path):
    depth, which = scene()
    v, u = np.mgrid[0:H, 0:W]
    x, y = (u - K.cx) / K.fx * depth, (v - K.cy) / K.fy * depth
    labels = np.where(which > 0, 10 * (which + 1), 1) * np.isfinite(depth)
    rgba = np.full((H, W), (255 << 24) | (180 << 16) | (180 << 8) | 180, dtype=np.uint32)
    path = tmp_path / "frame.pcd"
    header = (
        "# .PCD v0.7\nVERSION 0.7\nFIELDS label x y z rgba\nSIZE 4 4 4 4 4\nTYPE U F F F U\n"
        f"COUNT 1 1 1 1 1\nWIDTH {W}\nHEIGHT {H}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {H * W}\n"
        "DATA binary\n"
    )
    record = np.dtype([("l", "<u4"), ("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("c", "<u4")])
    body = np.empty(H * W, record)
    body["l"], body["x"], body["y"] = labels.ravel(), x.ravel(), y.ravel()
    body["z"], body["c"] = depth.ravel(), rgba.ravel()
    path.write_bytes(header.encode() + body.tobytes())
    frame = load_labelled_frame(path)
    assert frame.intrinsics.fx == pytest.approx(K.fx, rel=1e-3)
    assert frame.intrinsics.cy == pytest.approx(K.cy, abs=0.1)
    np.testing.assert_array_equal(frame.labels, labels)
    np.testing.assert_array_equal(np.isnan(frame.depth), np.isnan(depth))
    assert (frame.rgb == 180).all()


def test_a_file_that_is_no_pcd_is_refused_by_name(tmp_path):
    path = tmp_path / "frame.pcd"
    path.write_text("not a cloud\n")
    with pytest.raises(ValueError, match="frame.pcd"):
        load_labelled_frame(path)


def _pcd_header(**change: str) -> str:
    lines = {
        "FIELDS": "x y z rgba label",
        "SIZE": "4 4 4 4 4",
        "TYPE": "F F F U U",
        "COUNT": "1 1 1 1 1",
        "WIDTH": "4",
        "HEIGHT": "3",
        "POINTS": "12",
        "DATA": "binary",
    }
    lines.update(change)
    return "VERSION 0.7\n" + "".join(f"{key} {value}\n" for key, value in lines.items())


@pytest.mark.parametrize(
    "change, body_bytes, said",
    [
        ({"COUNT": "1 1 1 1 99999999999"}, 240, "COUNT"),  # PCL threw std::length_error
        ({"SIZE": "4 4 4 4 3"}, 240, "SIZE"),
        ({"TYPE": "F F F U X"}, 240, "TYPE"),
        ({"SIZE": "4 4 4"}, 240, "one value per field"),
        ({"POINTS": "13"}, 240, "is not POINTS"),
        ({"WIDTH": "-4"}, 240, "WIDTH"),
        ({"DATA": "zip"}, 240, "DATA"),
        ({}, 100, "binary body of 100 bytes"),
        ({"DATA": "binary_compressed"}, 4, "compressed body"),
        ({"DATA": "binary_compressed"}, 240, "compressed sizes"),
        ({"DATA": "ascii"}, 240, "point 0 has"),  # PCL's text reader read past its buffer
    ],
)
def test_a_pcd_header_its_body_cannot_match_is_refused_naming_the_field(
    tmp_path, change, body_bytes, said
):
    path = tmp_path / "frame.pcd"
    path.write_bytes(_pcd_header(**change).encode() + bytes(range(256))[:body_bytes])
    with pytest.raises(ValueError, match="frame.pcd") as refusal:
        load_labelled_frame(path)
    assert said in str(refusal.value)
    assert "\n" not in str(refusal.value)
