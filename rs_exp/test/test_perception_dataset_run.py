"""The dataset run on a small generated dataset: the same files on one process and on two,
and the same symbols as perceiving each failure after training on the samples in order."""

import json
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pybullet")
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from rs_exp.dataset.generate import GenerationOptions, generate  # noqa: E402
from rs_exp.perception.dataset_run import main  # noqa: E402
from rs_exp.perception.samples import dataset_samples  # noqa: E402
from rs_exp.results_io import read_rows  # noqa: E402
from rs_symbol_grounding.config import load_config  # noqa: E402
from rs_symbol_grounding.pipeline import evaluate, train  # noqa: E402

FAILURES, TRAINING = 6, 24


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    out = tmp_path_factory.mktemp("dataset")
    generate(
        GenerationOptions(out, jobs=1, failure_limit=FAILURES, training_limit=TRAINING, per_bag=12)
    )
    return out


def run(dataset, out: Path, jobs: int) -> dict:
    argv = ["--dataset", str(dataset), "--out", str(out), "--metrics", str(out / "m.csv")]
    assert main([*argv, "--jobs", str(jobs), "--no-progress"]) == 0
    return {row["name"]: row["value"] for row in read_rows(out / "m.csv")}


def test_two_processes_write_what_one_writes_and_what_perceiving_in_order_gives(dataset, tmp_path):
    one, two = tmp_path / "one", tmp_path / "two"
    run(dataset, one, 1)
    metrics = run(dataset, two, 2)
    for name in ("evaluation.json", "perceived.json"):
        assert (one / name).read_bytes() == (two / name).read_bytes(), name
    with np.load(one / "templates.npz") as a, np.load(two / "templates.npz") as b:
        assert sorted(a.files) == sorted(b.files)
        for key in a.files:
            np.testing.assert_array_equal(a[key], b[key])
    perception = train(dataset_samples(dataset, "training"), load_config())
    expected = evaluate(perception, dataset_samples(dataset, "failure"))
    perceived = json.loads((two / "perceived.json").read_text())
    assert perceived == [[c.to_text() for c in scene] for scene in expected.perceived]
    assert json.loads((two / "evaluation.json").read_text())["exact"] == expected.exact
    assert int(metrics["perception.dataset_failures"]) == FAILURES
    assert int(metrics["perception.dataset_run_jobs"]) == 2
    assert float(metrics["perception.dataset_run_s"]) == pytest.approx(
        float(metrics["perception.training_s"]) + float(metrics["perception.evaluation_s"]),
        abs=0.11,
    )
    assert float(metrics["perception.dataset_run_cpu_s"]) > 0
