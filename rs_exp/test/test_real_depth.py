"""The scoring of the object stage on labelled recordings (rs_exp.perception.real_depth)."""

import numpy as np

from rs_exp.perception.real_depth import main, score_frame


def labelled_scene():
    """A 40 x 40 frame: the table (1) below, object parts 20, 30, 40 and 50 on it."""
    labels = np.ones((40, 40), np.uint32)
    labels[:5] = 0  # no depth
    labels[10:20, 0:10] = 20
    labels[10:20, 10:20] = 30
    labels[25:35, 0:10] = 40
    labels[25:35, 20:30] = 50
    return labels


def test_each_part_is_found_merged_split_or_missed():
    labels = labelled_scene()
    objects = np.zeros((40, 40), np.int64)
    objects[10:20, 0:10] = 1  # part 20 exactly: found
    objects[10:20, 10:20] = 2  # part 30 and the table around it: under-segmented
    objects[5:10, 5:25] = 2
    objects[20:25, 5:25] = 2
    objects[25:35, 0:3] = 3  # part 40 in three pieces: over-segmented
    objects[25:35, 3:6] = 4
    objects[25:35, 6:10] = 5
    score = score_frame(objects, labels, stride=1, min_part_pixels=50)  # part 50: missed
    counts = (score.found, score.under_table, score.over, score.missed)
    assert score.parts == 4 and counts == (1, 1, 1, 1)
    assert score.recall == 0.25 and score.under == 0.25


def test_a_part_merged_with_another_object_is_under_segmented_with_objects():
    labels = labelled_scene()
    objects = np.zeros((40, 40), np.int64)
    objects[8:20, 0:20] = 1  # parts 20 and 30 as one, with a strip of the table
    score = score_frame(objects, labels, stride=1, min_part_pixels=50)
    assert score.under_objects == 2 and score.under_table == 0


def test_parts_smaller_than_the_minimum_and_the_stride_grid_are_respected():
    labels = labelled_scene()
    objects = np.where(labels >= 20, labels // 10, 0).astype(np.int64)
    assert score_frame(objects, labels, stride=2, min_part_pixels=50).found == 4
    assert score_frame(objects, labels, stride=1, min_part_pixels=101).parts == 0


def test_a_folder_without_the_recordings_is_one_line_and_exit_2(tmp_path, capsys):
    assert main(["--data", str(tmp_path)]) == 2
    error = capsys.readouterr().err.strip()
    assert error.startswith("real_depth_perception: error:") and "test*.pcd" in error
    assert "\n" not in error
