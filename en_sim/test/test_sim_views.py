"""Pictures of a situation (figure 7.4), the snapshot command, and the point cloud."""

import sys
from pathlib import Path

import matplotlib.image
import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from en_sim import (  # noqa: E402
    POINT_XYZRGB,
    ArenaMode,
    CameraInfo,
    Colour,
    Entrance,
    Simulator,
    load_config,
    point_cloud,
)
from en_sim.snapshot import concept_scene, main  # noqa: E402
from rs_util.concepts import VocabularyError  # noqa: E402

CONCEPTS = ["nearby-middle-blue-person", "nearby-left-red-ball", "distant-right-yellow-box"]


def test_the_snapshot_command_writes_the_pictures_of_figure_7_4(tmp_path, capsys):
    assert main(["--out", str(tmp_path), "--frames", "1", *CONCEPTS]) == 0
    printed = capsys.readouterr().out
    for kind in ("colour", "top", "side", "depth"):
        picture = matplotlib.image.imread(tmp_path / f"situation_{kind}.png")
        assert picture.shape[:2] == (480, 640), kind
        assert picture[:, :, :3].std() > 0.05, f"{kind} picture is blank"
    assert "ms per 640x480 frame" in printed


def test_in_the_colour_view_each_object_looks_nearest_to_its_own_of_the_four_colours():
    config = load_config(overrides={"camera.shadows": False})
    palette = {c.value: np.asarray(getattr(config.colours, c.value)) for c in Colour}
    with Simulator(config) as sim:
        sim.build(concept_scene(sim, CONCEPTS, Entrance.SOUTH, ArenaMode.ARENA))
        frame = sim.render()
        painted = {o.spec.colour.value: o.body for o in sim.obstacles.values()}
    for colour, body in painted.items():
        seen = np.median(frame.rgb[frame.labels == body].astype(float) / 255.0, axis=0)
        # Compare chromaticity: shading scales the brightness, not the hue.
        gaps = {
            c: np.linalg.norm(seen / seen.sum() - rgb / rgb.sum()) for c, rgb in palette.items()
        }
        assert min(gaps, key=gaps.get) == colour


def test_a_concept_with_an_unknown_word_or_without_its_position_is_rejected_naming_it():
    with Simulator() as sim, pytest.raises(VocabularyError, match="upstairs"):
        concept_scene(sim, ["nearby-upstairs-red-ball"], Entrance.WEST, ArenaMode.ARENA)
    with Simulator() as sim, pytest.raises(VocabularyError, match="needs a distance"):
        concept_scene(sim, ["middle-red-ball"], Entrance.WEST, ArenaMode.ARENA)


def test_the_point_cloud_is_organised_with_nan_where_there_is_no_depth():
    with Simulator() as sim:
        sim.build(concept_scene(sim, CONCEPTS, Entrance.WEST, ArenaMode.ARENA))
        frame = sim.render()
        cloud = sim.point_cloud(frame)
    assert cloud.xyz.shape == (480, 640, 3) and cloud.xyz.dtype == np.float32
    assert cloud.rgb.shape == (480, 640, 3) and cloud.rgb.dtype == np.uint8
    assert cloud.frame_id == "top_camera_rgb_optical_frame"
    no_depth = np.isnan(frame.depth)
    assert no_depth.any() and (~no_depth).any()
    assert np.isnan(cloud.xyz[no_depth]).all()
    assert np.array_equal(cloud.valid, ~no_depth)
    assert np.array_equal(cloud.xyz[:, :, 2], frame.depth, equal_nan=True)
    # A valid point projects back onto its own pixel.
    v, u = np.argwhere(cloud.valid)[len(np.argwhere(cloud.valid)) // 2]
    assert frame.info.project(cloud.xyz[v, u][None])[0] == pytest.approx((u, v), abs=1e-3)


def test_the_structured_cloud_has_the_fields_of_pcl_point_xyzrgb():
    depth = np.full((2, 3), 2.0, np.float32)
    depth[0, 0] = np.nan
    rgb = np.zeros((2, 3, 3), np.uint8)
    rgb[1, 2] = (255, 128, 1)
    tiny = load_config(overrides={"camera.width": 3, "camera.height": 2}).camera
    cloud = point_cloud(depth, rgb, CameraInfo.from_config(tiny)).to_structured()
    assert cloud.dtype == POINT_XYZRGB and cloud.shape == (2, 3)
    assert np.isnan(cloud["x"][0, 0]) and cloud["z"][1, 2] == 2.0
    assert cloud["rgb"][1, 2:3].view(np.uint32)[0] == 0xFF8001
