"""Dataset variants: made by name, kept beside the dataset, compared by name."""

import csv
import dataclasses

import numpy as np
import pytest

from rs_exp import workspace
from rs_exp.dataset import Dataset
from rs_exp.dataset.cli import main, options_of
from rs_exp.learners import make_batch_learner
from rs_exp.methods import Method
from rs_exp.scenario import load_scenario


def test_a_variant_lives_beside_the_dataset_and_its_features_beside_theirs(monkeypatch, tmp_path):
    monkeypatch.setenv("RS_WORKSPACE", str(tmp_path))
    assert workspace.dataset_dir() == tmp_path / "data" / "dataset"
    assert workspace.dataset_dir("facing") == tmp_path / "data" / "dataset_facing"
    assert workspace.situation_features_path("facing").name == "situation_features_facing.npy"
    assert workspace.situation_features_path(None).name == "situation_features.npy"
    with pytest.raises(ValueError, match="plain name"):
        workspace.dataset_dir("../elsewhere")


def test_a_non_symbolic_method_names_its_variant_and_keeps_it_out_of_the_config():
    method = Method.parse("non_symbolic/dynamic,dataset=facing,window=16")
    assert method.dataset == "facing" and method.needs_dataset
    assert method.config() == {"selection": "dynamic", "window": 16}
    assert Method.parse("non_symbolic/k10").dataset is None
    assert Method.parse("ground_truth/egreedy,epsilon=0.1").dataset is None


def test_the_learner_of_a_variant_compares_the_variant_s_features(monkeypatch, tmp_path):
    monkeypatch.setenv("RS_WORKSPACE", str(tmp_path))
    features = np.random.default_rng(0).random((2340, 450)).astype(np.float32)
    path = workspace.situation_features_path("facing")
    path.parent.mkdir(parents=True)
    np.save(path, features)
    learner = make_batch_learner(
        Method.parse("non_symbolic/k10,dataset=facing"), 3, 0, load_scenario("scenario1")
    )
    assert np.array_equal(learner.distances.features, features.astype(np.float64))
    with pytest.raises(FileNotFoundError, match="situation_features.npy"):
        make_batch_learner(Method.parse("non_symbolic/k10"), 3, 0, load_scenario("scenario1"))


def test_the_facing_variant_is_the_dataset_without_the_robot_s_heading_noise(tmp_path):
    out, metrics = tmp_path / "facing", tmp_path / "metrics.csv"

    def options(*argv):
        return dataclasses.replace(options_of(["--out", str(out), *argv])[0], out=None)

    assert options("--variant", "facing") == options(
        "--noise", "robot_yaw=0", "--training-limit", "0"
    )
    assert options("--variant", "facing_west") == options(
        "--noise", "robot_yaw=0", "--training-limit", "0", "--entrances", "west"
    )
    assert options("--variant", "still_west") == options(
        "--noise",
        "robot_yaw=0",
        "--noise",
        "robot_position=0",
        "--training-limit",
        "0",
        "--entrances",
        "west",
    )
    assert (
        main(
            [
                "--variant",
                "facing",
                "--out",
                str(out),
                "--limit",
                "1",
                "--jobs",
                "1",
                "--no-progress",
                "--metrics",
                str(metrics),
            ]
        )
        == 0
    )
    with Dataset.open(out) as dataset:
        assert dataset.index.generator["pose_noise"]["robot_yaw"] == 0.0
        assert dataset.index.generator["pose_noise"]["concept_yaw"] == 0.5
        assert dataset.index.generator["entrances"] == ["west", "south", "east"]
        assert [entry.kind for entry in dataset.entries] == ["failure"]
    rows = {row["name"] for row in csv.DictReader(metrics.open())}
    assert "dataset_facing.failure_situations" in rows and "dataset.size_bytes" not in rows


def test_the_variant_figures_name_their_dataset_and_stay_out_of_the_default_run():
    from rs_exp.figures import FIGURES, VARIANT_FIGURES, figure

    assert [spec.key for spec in VARIANT_FIGURES] == ["fig5.3-facing", "fig5.4-facing"]
    for spec in VARIANT_FIGURES:
        assert spec not in FIGURES and figure(spec.key) is spec
        assert spec.dataset_variants == ("facing",) and spec.needs_dataset
        assert {claim.method for claim in spec.claims} <= {m.name for m in spec.methods}
        assert spec.reference in {m.name for m in spec.methods}
        for method in spec.methods:
            method.config()  # every preset parses
    assert all(spec.dataset_variants == () for spec in FIGURES)
