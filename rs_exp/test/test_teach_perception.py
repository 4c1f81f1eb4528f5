"""Teaching perception on recorded real frames (rs_symbol_grounding.teaching, rs_exp's
teach_perception and camera_bag) on mOSD, when the recordings are in data/mOSD."""

from pathlib import Path

import numpy as np
import pytest

from rs_exp.perception import camera_bag, teach
from rs_symbol_grounding.messages import frame_from_images
from rs_symbol_grounding.pipeline import SymbolPerception
from rs_symbol_grounding.recordings import load_labelled_frame
from rs_symbol_grounding.teaching import LessonError, load_lessons
from rs_util.concepts import Concept

DATA = Path(__file__).resolve().parent / "data"
MOSD = Path(__file__).resolve().parents[2] / "data" / "mOSD"
needs_mosd = pytest.mark.skipif(
    not (MOSD / "learn").is_dir(), reason="the mOSD recordings are not in data/mOSD"
)


@pytest.fixture(scope="module")
def taught(tmp_path_factory):
    """Templates taught by mosd_lessons.yaml, written by the command, and their check."""
    out = tmp_path_factory.mktemp("taught") / "taught.npz"
    lessons = str(DATA / "mosd_lessons.yaml")
    assert teach.main(["--lessons", lessons, "--out", str(out)]) == 0
    config = teach.taught_config(teach.package_path(*teach.PROFILE))
    perception = SymbolPerception.load(out, config)
    held_out = load_lessons(DATA / "mosd_held_out.yaml", teach.ontology())
    return perception, teach.check(perception, held_out)


@needs_mosd
def test_boxes_taught_by_a_person_are_named_on_frames_no_lesson_showed(taught):
    perception, result = taught
    assert perception.templates.classes_ == ("box",)
    assert perception.templates.property_names_ == ("colour",)
    # 15 pointed boxes in 10 held-out scenes; 3 colours: chance is 1/3. Measured 12 / 15.
    assert result.type_accuracy >= 0.9
    assert result.accuracy >= 0.7
    colours = {p.colour for p in result.perceived if p is not None}
    assert len(colours) == 3


@needs_mosd
def test_the_node_path_perceives_the_taught_boxes_of_a_held_out_frame(taught):
    perception, _ = taught
    frame = load_labelled_frame(MOSD / "learn" / "learn8.pcd")
    concepts = perception.perceive(frame.rgb, frame.depth, frame.intrinsics)
    assert Concept.from_text({"type": "box", "colour": "red"}) in concepts


@needs_mosd
def test_a_camera_bag_holds_each_frame_at_the_kinect_rate_as_the_node_reads_it(tmp_path):
    out = tmp_path / "camera.bag"
    args = ["--data", str(MOSD), "--split", "learn", "--frames", "8,10", "--repeat", "2"]
    assert camera_bag.main([*args, "--out", str(out)]) == 0
    import rosbag

    with rosbag.Bag(str(out)) as bag:
        messages = list(bag.read_messages())
    assert [m.topic for m in messages] == list(camera_bag.TOPICS) * 4
    stamps = sorted({m.message.header.stamp.to_sec() for m in messages})
    np.testing.assert_allclose(np.diff(stamps), 1.0 / camera_bag.KINECT_RATE, atol=1e-6)
    rgb, depth, info = (m.message for m in messages[6:9])  # learn8 again
    frame = frame_from_images(rgb, depth, info)
    truth = load_labelled_frame(MOSD / "learn" / "learn8.pcd")
    np.testing.assert_array_equal(frame.rgb, truth.rgb)
    valid = np.isfinite(truth.depth)
    assert np.array_equal(np.isfinite(frame.depth), valid)
    assert np.max(np.abs(frame.depth[valid] - truth.depth[valid])) <= 0.0005 + 1e-6
    assert frame.intrinsics == pytest.approx(truth.intrinsics, abs=1e-9)


def lessons_file(tmp_path, lesson):
    (tmp_path / "frame.pcd").write_text("")
    path = tmp_path / "lessons.yaml"
    path.write_text("lessons:\n  - " + lesson + "\n")
    return path


@pytest.mark.parametrize(
    ("lesson", "field"),
    [
        ("{frame: frame.pcd, say: this is a red box, colour: red}", "unknown key 'colour'"),
        ("{frame: nothing.pcd, say: this is a red box}", "lessons[0].frame: no file"),
        ("{frame: frame.pcd}", "exactly one of 'say'"),
        ("{frame: frame.pcd, point: [3], say: this is a red box}", "lessons[0].point"),
        ("{frame: frame.pcd, say: this is a purple box}", "lessons[0].say"),
        ("{frame: frame.pcd, say: this is a red box and a ball}", "names 2 concepts"),
        ("{frame: frame.pcd, concept: {type: box, shade: red}}", "lessons[0].concept"),
    ],
)
def test_a_bad_lesson_is_one_line_naming_its_field_and_exit_2(tmp_path, capsys, lesson, field):
    path = lessons_file(tmp_path, lesson)
    assert teach.main(["--lessons", str(path), "--out", str(tmp_path / "t.npz")]) == 2
    error = capsys.readouterr().err.strip()
    assert error.startswith("teach_perception: error:") and field in error, error
    assert "\n" not in error and "Traceback" not in error
    assert not (tmp_path / "t.npz").exists()


def test_lessons_naming_different_properties_are_refused_naming_the_lesson(tmp_path):
    (tmp_path / "frame.pcd").write_text("")
    path = tmp_path / "lessons.yaml"
    path.write_text(
        "lessons:\n  - {frame: frame.pcd, say: this is a red box}\n"
        "  - {frame: frame.pcd, say: this is a red box on the left}\n"
    )
    with pytest.raises(LessonError, match=r"lessons\[1\]: names colour, location but"):
        load_lessons(path, teach.ontology())


def test_a_bad_frame_list_of_the_bag_tool_is_one_line_and_exit_2(tmp_path, capsys):
    assert camera_bag.main(["--data", str(tmp_path), "--frames", "a-b", "--out", "x.bag"]) == 2
    error = capsys.readouterr().err.strip()
    assert error.startswith("camera_bag: error: --frames") and "\n" not in error


@needs_mosd
def test_a_point_on_no_surface_is_one_line_naming_the_lesson_and_exit_2(tmp_path, capsys):
    path = tmp_path / "lessons.yaml"
    path.write_text(
        f"frames: {MOSD}\nlessons:\n"
        "  - {frame: learn/learn4.pcd, point: [0, 0], say: this is a red box}\n"
    )
    assert teach.main(["--lessons", str(path), "--out", str(tmp_path / "t.npz")]) == 2
    error = capsys.readouterr().err.strip()
    assert "lessons[0].point: no surface within 8 pixels of (0, 0) in learn4.pcd" in error, error
    assert "\n" not in error and not (tmp_path / "t.npz").exists()
