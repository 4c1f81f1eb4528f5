"""Bad input fails clearly: a truncated or foreign bag, an index that does not match the
bags; and a generation that fails leaves nothing half written."""

import json
import shutil
import sys
from pathlib import Path

import pytest
import rosbag
from std_msgs.msg import String

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from rs_exp.dataset import (  # noqa: E402
    CorruptBagError,
    Dataset,
    DatasetError,
    ForeignBagError,
    IndexMismatchError,
)
from rs_exp.dataset.generate import GenerationOptions, generate  # noqa: E402

BAG = "failures_000.bag"


@pytest.fixture(scope="module")
def original(tmp_path_factory):
    out = tmp_path_factory.mktemp("original")
    generate(GenerationOptions(out, jobs=1, failure_limit=4, training_limit=2, per_bag=2))
    return out


@pytest.fixture
def copy(original, tmp_path):
    folder = tmp_path / "dataset"
    shutil.copytree(original, folder)
    return folder


def edit_index(folder, change):
    path = folder / "index.json"
    data = json.loads(path.read_text())
    change(data)
    path.write_text(json.dumps(data))


def set_size(folder, name):
    def change(data):
        for bag in data["bags"]:
            if bag["name"] == name:
                bag["size"] = (folder / name).stat().st_size

    edit_index(folder, change)


def test_the_untouched_dataset_opens(copy):
    with Dataset.open(copy) as dataset:
        assert len(dataset) == 6


def test_a_truncated_bag_is_named_with_its_size(copy):
    path = copy / BAG
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    with pytest.raises(IndexMismatchError, match=rf"{BAG}: \d+ bytes, the index says \d+"):
        Dataset.open(copy)


def test_a_truncated_bag_of_the_right_size_in_the_index_is_a_corrupt_bag(copy):
    path = copy / BAG
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    set_size(copy, BAG)
    with pytest.raises(CorruptBagError, match=rf"{BAG}: not a readable bag") as error:
        Dataset.open(copy)
    assert error.value.path == str(path)


def test_a_file_that_is_no_bag_is_a_corrupt_bag(copy):
    (copy / BAG).write_bytes(b"#ROSBAG V2.0\n" + b"\0" * 64)
    set_size(copy, BAG)
    with pytest.raises(CorruptBagError, match=BAG):
        Dataset.open(copy)


def test_a_foreign_bag_is_named_with_the_topics_it_has(copy):
    with rosbag.Bag(str(copy / BAG), "w") as bag:
        bag.write("/chatter", String(data="hello"))
    set_size(copy, BAG)
    with pytest.raises(ForeignBagError, match=r"/ground_truth .*missing.*/chatter"):
        Dataset.open(copy)


def test_a_missing_bag_is_named(copy):
    (copy / BAG).unlink()
    with pytest.raises(IndexMismatchError, match=f"{BAG}: listed in the index but missing"):
        Dataset.open(copy)


def test_an_index_whose_label_differs_from_the_bag_is_caught_when_verifying(copy):
    # Sample 0 is situation 0, with nothing in front of the entrance: give it a concept.
    edit_index(
        copy, lambda data: data["samples"][0]["concepts"].append(data["samples"][1]["concepts"][0])
    )
    with pytest.raises(IndexMismatchError, match=rf"{BAG}: the sample at 1.000 s is"):
        Dataset.open(copy)
    Dataset.open(copy, verify=False).close()  # the quick checks pass


def test_an_index_with_a_stamp_the_bag_does_not_have_is_caught(copy):
    edit_index(copy, lambda data: data["samples"][0].update(stamp_ns=123))
    with pytest.raises(IndexMismatchError, match=BAG):
        Dataset.open(copy)
    with (
        Dataset.open(copy, verify=False) as dataset,
        pytest.raises(IndexMismatchError, match=rf"{BAG}: no .* at 0.000 s"),
    ):
        dataset.sample(0)


def test_an_index_counting_other_samples_than_its_bag_is_caught(copy):
    edit_index(copy, lambda data: data["samples"].pop(0))
    with pytest.raises(IndexMismatchError, match=f"{BAG} is listed with 2 samples but 1"):
        Dataset.open(copy)


@pytest.mark.parametrize(
    "text", ["", "{", "[]", '{"format": "other"}', '{"format": "rs_exp.dataset/1", "bags": [{}]}']
)
def test_a_broken_index_is_named(copy, text):
    (copy / "index.json").write_text(text)
    with pytest.raises(DatasetError, match="index.json"):
        Dataset.open(copy)


def test_a_folder_without_index_is_no_dataset(tmp_path):
    with pytest.raises(DatasetError, match="no dataset index"):
        Dataset.open(tmp_path)


def test_a_generation_that_fails_leaves_no_half_bag_and_no_index(copy, tmp_path, monkeypatch):
    from rs_exp.dataset import render

    calls = []

    def failing(sim, planned):
        calls.append(planned)
        if len(calls) == 3:  # the first sample of the second bag
            raise RuntimeError("renderer died")
        return real(sim, planned)

    real = render.render_sample
    monkeypatch.setattr(render, "render_sample", failing)
    for out in (tmp_path / "fresh", copy):  # a new folder, and over an earlier dataset
        calls.clear()
        with pytest.raises(RuntimeError, match="renderer died"):
            generate(GenerationOptions(out, jobs=1, failure_limit=4, training_limit=2, per_bag=2))
        assert not (out / "index.json").exists()  # the folder is no dataset any more
        assert not list(out.glob(".*.partial"))
        assert (out / BAG).exists()  # the first bag was complete
    assert sorted(p.name for p in (tmp_path / "fresh").iterdir()) == [".generation.json", BAG]


def _truncate(folder):
    path = folder / BAG
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])


def _truncate_and_resize(folder):
    _truncate(folder)
    set_size(folder, BAG)


def _foreign(folder):
    with rosbag.Bag(str(folder / BAG), "w") as bag:
        bag.write("/chatter", String(data="hello"))
    set_size(folder, BAG)


def _no_bag(folder):
    (folder / BAG).write_bytes(b"#ROSBAG V2.0\n" + b"\0" * 64)
    set_size(folder, BAG)


BAD_BAGS = {
    "truncated": (_truncate, "the index says"),
    "truncated_resized": (_truncate_and_resize, "not a readable bag"),
    "foreign": (_foreign, "/chatter"),
    "not_a_bag": (_no_bag, BAG),
    "missing": (lambda folder: (folder / BAG).unlink(), "listed in the index but missing"),
}


@pytest.mark.parametrize("case", BAD_BAGS)
def test_the_feature_command_refuses_a_bad_bag_in_one_line(copy, tmp_path, capsys, case):
    from rs_exp.situation_features import main

    change, words = BAD_BAGS[case]
    change(copy)
    out = tmp_path / "features.npy"
    assert main(["--dataset", str(copy), "--out", str(out), "--jobs", "1"]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("situation_features: error: "), lines
    assert words in lines[0] and BAG in lines[0] and "Traceback" not in lines[0], lines
    assert not out.exists()
