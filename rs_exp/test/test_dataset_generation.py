"""The generator is deterministic for a seed, in any worker and order, and reports metrics."""

import csv
import dataclasses
import multiprocessing
import os
import signal
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from en_sim import Simulator  # noqa: E402
from rs_exp.dataset import Dataset  # noqa: E402
from rs_exp.dataset.cli import is_current, main  # noqa: E402
from rs_exp.dataset.generate import (  # noqa: E402
    GenerationOptions,
    WorkerDiedError,
    generate,
    plan_bags,
)
from rs_exp.dataset.plan import Visibility, failure_samples, training_samples  # noqa: E402
from rs_exp.dataset.render import (  # noqa: E402
    REDRAW_STREAM,
    dataset_config,
    render_sample,
    render_visible,
)
from rs_exp.situations import redraw_poses  # noqa: E402


def files(folder):
    return {path.name: path.read_bytes() for path in sorted(Path(folder).iterdir())}


def test_the_same_seed_gives_the_same_bytes_in_one_process_and_in_two_workers(tmp_path):
    small = {"failure_limit": 3, "training_limit": 2, "per_bag": 2}
    generate(GenerationOptions(tmp_path / "one", jobs=1, **small))
    generate(GenerationOptions(tmp_path / "two", jobs=2, **small))
    one, two = files(tmp_path / "one"), files(tmp_path / "two")
    assert list(one) == [
        ".generation.json",
        "failures_000.bag",
        "failures_001.bag",
        "index.json",
        "training_000.bag",
    ]
    assert one == two


def test_resuming_keeps_whole_bags_and_renders_the_missing_and_the_cut_short_ones(
    tmp_path, monkeypatch
):
    from rs_exp.dataset import render

    small = {"jobs": 1, "failure_limit": 4, "training_limit": 2, "per_bag": 2}
    out = tmp_path / "dataset"
    generate(GenerationOptions(out, **small))
    original = files(out)
    (out / "failures_000.bag").unlink()
    cut = out / "failures_001.bag"
    cut.write_bytes(cut.read_bytes()[:1000])
    rendered = []
    real = render.render_sample
    monkeypatch.setattr(
        render,
        "render_sample",
        lambda sim, planned, *redraws: (
            rendered.append((planned.kind, planned.index)) or real(sim, planned, *redraws)
        ),
    )
    generate(GenerationOptions(out, resume=True, **small))
    failure_bags = plan_bags(GenerationOptions(out, **small))[:2]
    planned = [(s.kind, s.index) for plan in failure_bags for s in plan.samples]  # no training
    assert list(dict.fromkeys(rendered)) == planned
    assert files(out) == original
    rendered.clear()
    generate(GenerationOptions(out, resume=True, seed=5, **small))  # other options: all anew
    assert len(set(rendered)) == 6


def test_a_worker_that_dies_stops_the_run_with_a_hint_to_resume(tmp_path):
    out = tmp_path / "dataset"
    killed = []

    def kill_a_worker(_):
        if not killed:  # after the first sample: both workers are rendering
            worker = multiprocessing.active_children()[0]
            os.kill(worker.pid, signal.SIGKILL)
            killed.append(worker.pid)

    options = GenerationOptions(out, jobs=2, failure_limit=6, training_limit=0, per_bag=2)
    with pytest.raises(WorkerDiedError, match="--resume"):
        generate(options, kill_a_worker)
    assert killed and not (out / "index.json").exists()
    result = generate(dataclasses.replace(options, resume=True))
    assert len(result.index.entries) == 6 and not list(out.glob(".*.partial"))


def test_a_sample_renders_the_same_after_other_samples_as_in_a_fresh_simulator():
    first, second = failure_samples()[700], training_samples()[300]
    with Simulator(dataset_config()) as sim:
        alone = render_sample(sim, first)
    with Simulator(dataset_config()) as sim:
        render_sample(sim, second)
        render_sample(sim, failure_samples()[5])
        after = render_sample(sim, first)
    assert alone.rgb.tobytes() == after.rgb.tobytes()
    assert alone.depth.tobytes() == after.depth.tobytes()
    assert alone.truth == after.truth


def test_another_seed_gives_other_images(tmp_path):
    small = {"jobs": 1, "failure_limit": 1, "training_limit": 0}
    generate(GenerationOptions(tmp_path / "a", seed=1, **small))
    generate(GenerationOptions(tmp_path / "b", seed=2, **small))
    with Dataset.open(tmp_path / "a") as a, Dataset.open(tmp_path / "b") as b:
        assert not np.array_equal(a.sample(0).depth, b.sample(0).depth, equal_nan=True)


def test_the_command_writes_the_dataset_and_replaces_only_its_own_metrics(tmp_path, capsys):
    metrics = tmp_path / "metrics.csv"
    metrics.write_text("name,value,unit\nother.metric,1,s\ndataset.size_bytes,0,bytes\n")
    out = tmp_path / "dataset"
    assert (
        main(
            [
                "--out",
                str(out),
                "--jobs",
                "1",
                "--limit",
                "2",
                "--no-progress",
                "--metrics",
                str(metrics),
            ]
        )
        == 0
    )
    rows = {row["name"]: row for row in csv.DictReader(metrics.open())}
    assert rows["other.metric"]["value"] == "1"
    assert rows["dataset.failure_situations"]["value"] == "2"
    assert rows["dataset.training_samples"]["value"] == "2"
    size = sum(path.stat().st_size for path in out.iterdir())
    assert int(rows["dataset.size_bytes"]["value"]) == size
    assert float(rows["dataset.generation_s"]["value"]) > 0
    assert rows["dataset.frames_per_s"]["unit"] == "frames/s"
    assert "4 samples in 2 bags" in capsys.readouterr().out
    with Dataset.open(out) as dataset:
        assert len(dataset) == 4


def test_the_command_rejects_impossible_options(tmp_path, capsys):
    assert main(["--out", str(tmp_path), "--jobs", "0", "--metrics", str(tmp_path / "m.csv")]) == 2
    assert "--jobs" in capsys.readouterr().err


def test_the_index_records_the_pose_noise_and_a_facing_robot_renders_only_failures(tmp_path):
    out = tmp_path / "facing"
    assert (
        main(
            [
                "--out",
                str(out),
                "--jobs",
                "1",
                "--limit",
                "2",
                "--training-limit",
                "0",
                "--noise",
                "robot_yaw=0",
                "--no-progress",
                "--metrics",
                str(tmp_path / "m.csv"),
            ]
        )
        == 0
    )
    with Dataset.open(out) as dataset:
        assert dataset.index.generator["pose_noise"] == {
            "robot_position": 0.25,
            "robot_yaw": 0.0,
            "concept_position": 0.25,
            "concept_yaw": 0.5,
        }
        assert [entry.kind for entry in dataset.entries] == ["failure", "failure"]
        for entry in dataset.entries:
            z, w = entry.truth.robot_pose.orientation[2:]
            stand = {"west": 0.0, "south": np.pi / 2, "east": np.pi}[entry.truth.place]
            assert abs(np.angle(np.exp(1j * (2 * np.arctan2(z, w) - stand)))) < 1e-5


@pytest.mark.parametrize("noise", ["robot_heading=0", "robot_yaw=-1", "robot_yaw=much"])
def test_the_command_refuses_unknown_or_impossible_pose_noise(tmp_path, capsys, noise):
    assert (
        main(["--out", str(tmp_path / "d"), "--noise", noise, "--metrics", str(tmp_path / "m.csv")])
        == 2
    )
    assert "pose noise" in capsys.readouterr().err and not (tmp_path / "d").exists()


HIDDEN = 97
"""A failure whose planned poses turn its nearby ball on the left out of the camera's view."""


def test_a_concept_out_of_view_is_drawn_again_until_every_concept_shows():
    planned = failure_samples()[HIDDEN]
    with Simulator(dataset_config()) as sim:
        first = render_sample(sim, planned)
        shown = render_visible(sim, planned)
        again = render_visible(sim, planned)
        kept = render_visible(sim, planned, visibility=Visibility(min_pixels=0))
    assert min(c.pixels for c in first.truth.placed) < Visibility().min_pixels
    assert shown.truth.redraws >= 1
    assert min(c.pixels for c in shown.truth.placed) >= Visibility().min_pixels
    assert shown.truth.label == first.truth.label and shown.truth.index == HIDDEN
    assert shown.truth.robot_pose != first.truth.robot_pose  # the noise, not the scene
    assert again.truth == shown.truth and again.rgb.tobytes() == shown.rgb.tobytes()
    assert kept.truth == first.truth and kept.truth.redraws == 0


def test_when_no_draw_shows_every_concept_the_draw_that_shows_them_best_is_kept():
    planned = failure_samples()[HIDDEN]
    impossible = Visibility(min_pixels=10**7, max_redraws=3)
    with Simulator(dataset_config()) as sim:
        kept = render_visible(sim, planned, visibility=impossible)
        rng = np.random.default_rng([planned.noise_seed, REDRAW_STREAM])
        draws = [planned] + [
            dataclasses.replace(planned, situation=redraw_poses(planned.situation, rng))
            for _ in range(3)
        ]
        least = [min(c.pixels for c in render_sample(sim, d).truth.placed) for d in draws]
    assert kept.truth.redraws == int(np.argmax(least))
    assert min(c.pixels for c in kept.truth.placed) == max(least)


def test_the_index_records_the_redraws_and_a_dataset_is_current_for_its_own_options(tmp_path):
    out = tmp_path / "dataset"
    argv = ["--out", str(out), "--limit", "3", "--training-limit", "0", "--per-bag", "3"]
    assert not is_current(argv)
    assert main([*argv, "--jobs", "1", "--no-progress", "--metrics", str(tmp_path / "m.csv")]) == 0
    assert is_current(argv)
    assert not is_current([*argv, "--min-visible-pixels", "100"])
    with Dataset.open(out) as dataset:
        assert dataset.index.generator["visibility"] == Visibility().to_dict()
        for entry, position in zip(dataset.entries, range(len(dataset)), strict=True):
            assert dataset.sample(position).ground_truth.redraws == entry.truth.redraws
            assert all(c.pixels >= Visibility().min_pixels for c in entry.truth.placed)
    rows = {row["name"]: row["value"] for row in csv.DictReader((tmp_path / "m.csv").open())}
    assert rows["dataset.concepts_below_min_pixels"] == "0"
    redrawn = sum(entry.truth.redraws > 0 for entry in Dataset.open(out).entries)
    assert int(rows["dataset.redrawn_samples"]) == redrawn >= 1  # situation 1170 is redrawn
    assert int(rows["dataset.redraws"]) >= redrawn


@pytest.mark.parametrize("option", [["--min-visible-pixels", "-1"], ["--max-redraws", "-2"]])
def test_the_command_refuses_a_negative_visibility_rule(tmp_path, capsys, option):
    assert main(["--out", str(tmp_path / "d"), *option, "--metrics", str(tmp_path / "m.csv")]) == 2
    assert "visibility" in capsys.readouterr().err and not (tmp_path / "d").exists()
