"""Reproduce the thesis figures: ``rosrun rs_exp reproduce [--quick] [--out DIR]``.

For every figure of :data:`rs_exp.figures.FIGURES` (or those named by ``--figures``) it runs
all curves (1000 runs each, the thesis's 3.7; ``--quick``: 100 runs, a smoke check that
finishes well within 3 minutes) and writes into the results folder (default
``<workspace>/results``, :mod:`rs_exp.workspace`):

- ``<figure>.png``: one panel per scenario, one curve per method, 95% bands;
- ``<figure>/<scenario>__<method>.csv``: ``attempt,mean,ci_low,ci_high`` per curve;
- ``<figure>/welch.csv``: Welch's t-test of per-run final means against the reference;
- ``summary.csv``: ``figure,scenario,method,final_mean,auc,runs,attempts``;
- ``metrics.csv``: ``name,value,unit`` (state counts, wall times, the speech round trip,
  the wall and CPU time of every stage as ``reproduce.stage_<name>.wall_s`` / ``.cpu_s``);
- ``oracle_share.csv``, ``oracle_share.png``: every learner's final mean as a share of
  the oracle's (:mod:`rs_exp.oracle_share`);
- ``speech/round_trip.csv``, ``speech/confusions.csv``: the robot's voice heard by its ears;
- ``REPORT.md``: the figures with each number beside the thesis's.

The live demo (not with ``--quick``) runs in its own process beside the other stages.

Figures that compare recorded sensor data need the RGBD dataset (``data/dataset``) and the
features of its snapshots: the full run generates both when they are missing (several
minutes, once); ``--quick`` uses them if they are there and skips those figures if not.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

from rs_exp import situation_features, workspace
from rs_exp.curve import Curve
from rs_exp.figures import FIGURES, VARIANT_FIGURES, FigureSpec, figure
from rs_exp.oracle_share import write_share
from rs_exp.plotting import save_figure
from rs_exp.report import write_report
from rs_exp.results_io import SUMMARY_COLUMNS, merge_rows, read_rows, update_metrics
from rs_exp.runner import CurveSpec, run_curves
from rs_exp.scenario import load_scenario
from rs_exp.stages import StageClock
from rs_util.atomic_files import atomic_output
from rs_util.cli import ArgumentParser, InputError, entry_point, non_negative_int, positive_int
from rs_util.stats import welch_t_test

FULL_RUNS = 1000
QUICK_RUNS = 100


def figure_specs(spec: FigureSpec, runs: int, seed: int) -> list[CurveSpec]:
    """The curves of a figure: every scenario x method."""
    return [
        CurveSpec(scenario, method, runs=runs, seed=seed)
        for scenario in spec.scenarios
        for method in spec.methods
    ]


def reproduce_figure(
    spec: FigureSpec, out: Path, runs: int, seed: int, jobs: int | None, progress: bool = True
) -> tuple[list[Curve], float]:
    """Run, plot and tabulate one figure; returns its curves and its wall time in seconds."""
    start = time.perf_counter()
    curves = run_curves(figure_specs(spec, runs, seed), jobs=jobs, progress=progress)
    wall = time.perf_counter() - start

    folder = out / spec.key
    folder.mkdir(parents=True, exist_ok=True)
    for curve in curves:
        curve.write_csv(folder / f"{curve.file_stem()}.csv")
    panels = [
        (scenario, [c for c in curves if c.scenario == scenario]) for scenario in spec.scenarios
    ]
    save_figure(panels, out / f"{spec.key}.png", spec.title)
    merge_rows(
        out / "summary.csv",
        SUMMARY_COLUMNS,
        [
            {
                "figure": spec.key,
                "scenario": c.scenario,
                "method": c.method,
                "final_mean": f"{c.final_mean:.4f}",
                "auc": f"{c.auc:.4f}",
                "runs": c.runs,
                "attempts": c.attempts,
            }
            for c in curves
        ],
        key=("figure", "scenario", "method"),
    )
    _write_welch(spec, curves, folder / "welch.csv")
    if spec.shows_learned_rules:
        _write_learned_rules(spec, seed, folder / LEARNED_RULES)
    return curves, wall


LEARNED_RULES = "learned_rules.md"
"""What the symbolic recoverer learned of a figure's rules over the scene, for the report."""


def _write_learned_rules(spec: FigureSpec, seed: int, path: Path) -> None:
    from rs_exp import learned_rules

    lines = []
    for name in spec.scenarios:
        answers = learned_rules.learn_and_ask_runs(load_scenario(name), seed=seed)
        lines += learned_rules.markdown(name, learned_rules.METHOD, learned_rules.ATTEMPTS, answers)
    with atomic_output(path, encoding="utf-8") as stream:
        stream.write("\n".join(lines))


def _write_welch(spec: FigureSpec, curves: list[Curve], path: Path) -> None:
    with open(path, "w", newline="", encoding="utf-8") as stream:
        writer = csv.writer(stream)
        writer.writerow(["scenario", "method", "reference", "mean", "reference_mean", "t", "p"])
        for scenario in spec.scenarios:
            reference = [c for c in curves if c.scenario == scenario and c.method == spec.reference]
            if not reference:
                continue
            for curve in curves:
                if curve.scenario != scenario or curve.method == spec.reference:
                    continue
                test = welch_t_test(curve.final_means, reference[0].final_means)
                writer.writerow(
                    [
                        scenario,
                        curve.method,
                        spec.reference,
                        f"{test.mean_a:.4f}",
                        f"{test.mean_b:.4f}",
                        f"{test.statistic:.3f}",
                        f"{test.p_value:.3g}",
                    ]
                )


def prepare_dataset(out: Path, jobs: int | None, progress: bool) -> list[tuple[str, object, str]]:
    """The RGBD dataset (generated when missing, or made with other options than today's)
    and its situation features (thesis 3.8)."""
    from rs_exp.dataset.cli import is_current
    from rs_exp.dataset.cli import main as generate_dataset

    folder, generation = workspace.dataset_dir(), workspace.dataset_metrics_path()
    if not is_current(["--out", str(folder)]):
        print(f"dataset: generating {folder} (docs/dataset.md)", flush=True)
        argv = ["--out", str(folder), "--metrics", str(generation), "--resume"]
        argv += ["--jobs", str(jobs)] if jobs else []
        argv += [] if progress else ["--no-progress"]
        if generate_dataset(argv) != 0:
            raise SystemExit("reproduce: the dataset could not be generated")
    # The generation run's measurements (size, time, frames per second) go with the dataset.
    measured: list[tuple[str, object, str]] = [
        (r["name"], r["value"], r["unit"]) for r in read_rows(generation)
    ]
    # The heading-invariant feature sets of non_symbolic/discovery and /views, beside the
    # thesis's.
    for kind in (situation_features.HUE_DEPTH, situation_features.HUE_DEPTH_DOORWAY):
        if not situation_features.is_current(folder, kind=kind):
            built = situation_features.ensure(folder, jobs=jobs, progress=progress, kind=kind)
            print(f"features: {built}", flush=True)
    if situation_features.is_current(folder):
        return measured
    start = time.perf_counter()
    path = situation_features.ensure(folder, jobs=jobs, progress=progress)
    print(f"features: {path}", flush=True)
    return measured + [
        ("features.situations", len(situation_features.np.load(path, mmap_mode="r")), "situations"),
        ("features.wall_s", f"{time.perf_counter() - start:.2f}", "s"),
    ]


def prepare_variant(name: str, jobs: int | None, progress: bool) -> list[tuple[str, object, str]]:
    """A dataset variant (``generate_dataset --variant name``) and its situation features,
    for the figures of :data:`rs_exp.figures.VARIANT_FIGURES` when they are asked for."""
    from rs_exp.dataset.cli import is_current
    from rs_exp.dataset.cli import main as generate_dataset

    folder = workspace.dataset_dir(name)
    metrics = folder.parent / f"{folder.name}_metrics.csv"
    if not is_current(["--variant", name, "--out", str(folder)]):
        print(f"dataset: generating the variant {name} into {folder}", flush=True)
        argv = ["--variant", name, "--out", str(folder), "--metrics", str(metrics), "--resume"]
        argv += ["--jobs", str(jobs)] if jobs else []
        argv += [] if progress else ["--no-progress"]
        if generate_dataset(argv) != 0:
            raise SystemExit(f"reproduce: the dataset variant {name} could not be generated")
    print(
        f"features: {situation_features.ensure(variant=name, jobs=jobs, progress=progress)}",
        flush=True,
    )
    prefix = f"{folder.name}."  # the variant's own rows (generate_dataset names them so)
    return [
        (r["name"], r["value"], r["unit"])
        for r in read_rows(metrics)
        if r["name"].startswith(prefix)
    ]


def prepare_perception(out: Path, progress: bool = True) -> list[tuple[str, object, str]]:
    """Symbol perception trained on the dataset's training samples and evaluated on its
    failures (thesis 7.7), unless done since the dataset was made; the pictures of figure
    7.4 (c) and the confusion matrices into ``out``/perception; its measurements."""
    from rs_exp.perception.dataset_run import main as run_perception
    from rs_exp.perception.figures import main as draw_perception

    index, perceived = workspace.dataset_dir() / "index.json", workspace.perceived_path()
    measured = perceived.parent / "metrics.csv"
    if not (perceived.is_file() and perceived.stat().st_mtime >= index.stat().st_mtime):
        print("perception: training on 720 samples, evaluating on 2340 failures", flush=True)
        argv = [
            "--dataset",
            str(workspace.dataset_dir()),
            "--out",
            str(perceived.parent),
            "--metrics",
            str(measured),
        ] + ([] if progress else ["--no-progress"])
        if run_perception(argv) != 0:
            raise SystemExit("reproduce: symbol perception could not be trained")
    pictures = out / "perception"
    for stale in pictures.glob("*.png"):
        stale.unlink()  # the examples of earlier templates
    draw_perception(
        [
            "--dataset",
            str(workspace.dataset_dir()),
            "--templates",
            str(perceived.parent / "templates.npz"),
            "--evaluation",
            str(perceived.parent / "evaluation.json"),
            "--out",
            str(pictures),
        ]
    )
    return [(r["name"], r["value"], r["unit"]) for r in read_rows(measured)]


def prepare_real_depth() -> list[tuple[str, object, str]]:
    """The object stage on the test split of the public labelled Kinect recordings, when
    they are in ``data/mOSD`` (`rs_exp.perception.real_depth` tells how to fetch them)."""
    from rs_exp.perception import real_depth

    print("perception: the object stage on mOSD's test frames (real depth)", flush=True)
    return real_depth.measure(workspace.real_depth_dir(), "test")


SPEECH_SENTENCES = 200
QUICK_SPEECH_SENTENCES = 10
"""Sentences of the speech round trip; in noise the decoder takes about 0.5 s of one core a
sentence (clean about 0.2 s; 130 s of CPU for the 200, both conditions), so the quick run
hears only a few; the sentences are heard on ``--jobs`` processes."""


def prepare_speech(
    out: Path, sentences: int, seed: int, jobs: int | None = None, progress: bool = True
) -> list:
    """The round trip of the robot's voice and ears (thesis 3.4): espeak-ng speaks sentences
    drawn from the grammar, the recogniser hears them, clean and at 10 dB SNR; the trials
    and confusions into ``out``/speech; its measurements."""
    from rs_speech.round_trip_cli import measure

    print(f"speech: {sentences} sentences spoken and heard, clean and at 10 dB SNR", flush=True)
    started = time.perf_counter()
    rows = measure(out / "speech", sentences, seed, 10.0, progress=progress, jobs=jobs or None)
    return [*rows, ("speech.wall_s", f"{time.perf_counter() - started:.2f}", "s")]


def _run_figure(
    spec: FigureSpec,
    out: Path,
    runs: int,
    seed: int,
    jobs: int | None,
    have_dataset: bool,
    progress: bool,
) -> list[tuple[str, object, str]]:
    """Run one figure of the main job (without the curves whose recorded data is missing);
    its wall-time row."""
    perceived = workspace.perceived_path().is_file()
    missing = [
        m
        for m in spec.methods
        if (m.needs_dataset and not have_dataset) or (m.perceives and not perceived)
    ]
    if missing:
        # Quick mode before any full run: the curves that need recorded data wait for it.
        spec = dataclasses.replace(spec, methods=tuple(m for m in spec.methods if m not in missing))
        print(
            f"{spec.key}: without {', '.join(m.name for m in missing)} in quick mode "
            "(the full run makes the dataset they need)"
        )
        if not spec.methods:
            return []
    print(f"{spec.key}: {len(spec.scenarios) * len(spec.methods)} curves x {runs} runs", flush=True)
    curves, wall = reproduce_figure(spec, out, runs, seed, jobs, progress=progress)
    for curve in curves:
        print(
            f"  {curve.scenario:<12} {curve.method:<40} final {curve.final_mean:.3f}"
            f"  auc {curve.auc:.3f}"
        )
    print(f"  wall time {wall:.1f} s", flush=True)
    return [(f"{spec.key}.wall_s", f"{wall:.2f}", "s")]


def _batch_stages(
    args: argparse.Namespace, out: Path, runs: int, clock: StageClock
) -> list[tuple[str, object, str]]:
    """The stages of the main job but the live demo, each timed on ``clock``; their rows."""
    metrics: list[tuple[str, object, str]] = []
    progress = not args.no_progress
    have_dataset = (workspace.dataset_dir() / "index.json").is_file()
    if any(figure(key).needs_dataset for key in args.figures) and (have_dataset or not args.quick):
        with clock.stage("dataset"):
            metrics += prepare_dataset(out, args.jobs, progress=progress)
        have_dataset = True
    if (
        have_dataset
        and any(figure(key).needs_perception for key in args.figures)
        and (workspace.perceived_path().is_file() or not args.quick)
    ):
        with clock.stage("perception"):
            metrics += prepare_perception(out, progress=progress)
    if (workspace.real_depth_dir() / "test").is_dir():
        with clock.stage("real_depth"):
            metrics += prepare_real_depth()
    if args.speech if args.speech is not None else True:
        sentences = QUICK_SPEECH_SENTENCES if args.quick else SPEECH_SENTENCES
        with clock.stage("speech"):
            metrics += prepare_speech(out, sentences, args.seed, args.jobs, progress=progress)
    for name in sorted({v for key in args.figures for v in figure(key).dataset_variants}):
        with clock.stage(f"variant_{name}"):
            metrics += prepare_variant(name, args.jobs, progress=progress)
    for key in args.figures:
        with clock.stage(key):
            metrics += _run_figure(
                figure(key), out, runs, args.seed, args.jobs, have_dataset, progress
            )
    return metrics


class _Demo:
    """The live demo (100 attempts of scenario 1 in the simulator, twice) in its own process
    beside the batch stages: its rows go to ``out``/metrics.csv when it ends, its time to
    ``clock`` as the stage ``demo`` (:meth:`join`, timed as ``demo_wait``, is what the job
    waited for it)."""

    def __init__(self, out: Path, clock: StageClock) -> None:
        print("demo: 100 attempts of scenario 1 in the simulator, twice", flush=True)
        command = [sys.executable, "-m", "rs_exp.live_demo"]
        command += ["--metrics", str(out / "metrics.csv"), "--out", str(out / "live_demo")]
        self._started = time.perf_counter()
        self._clock = clock
        self._process = subprocess.Popen(command)
        self._thread = threading.Thread(target=self._wait, name="live demo", daemon=True)
        self._thread.start()

    def _wait(self) -> None:
        _, status, usage = os.wait4(self._process.pid, 0)  # its CPU time, its launch's too
        self._process.returncode = os.waitstatus_to_exitcode(status)
        wall = time.perf_counter() - self._started
        self._clock.record_beside("demo", wall, usage.ru_utime + usage.ru_stime)
        if self._process.returncode != 0:
            print("demo: failed; see its log above", flush=True)

    def join(self) -> None:
        self._thread.join()

    def stop(self) -> None:
        """End the demo early (the job failed): SIGINT, so that it ends its launch."""
        if self._thread.is_alive():
            self._process.send_signal(signal.SIGINT)
            self._thread.join(timeout=60)


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    parser = ArgumentParser(
        prog="reproduce",
        description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="Outputs: <figure>.png, <figure>/*.csv, summary.csv, metrics.csv, REPORT.md.",
    )
    parser.add_argument(
        "--out", type=Path, default=None, help="results folder (default: <workspace>/results)"
    )
    parser.add_argument(
        "--quick",
        action="store_true",
        help=f"{QUICK_RUNS} runs per curve instead of {FULL_RUNS} (smoke check)",
    )
    parser.add_argument(
        "--runs", type=positive_int, default=None, help="runs per curve (overrides --quick)"
    )
    parser.add_argument(
        "--seed", type=non_negative_int, default=0, help="seed of all runs (default 0)"
    )
    parser.add_argument(
        "--jobs",
        type=positive_int,
        default=None,
        help="worker processes (default: all cores); results do not depend on it",
    )
    parser.add_argument(
        "--figures",
        nargs="+",
        default=[f.key for f in FIGURES],
        metavar="KEY",
        help="figures to run (default: all: "
        f"{', '.join(f.key for f in FIGURES)}; also on dataset variants: "
        f"{', '.join(f.key for f in VARIANT_FIGURES)})",
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bars")
    parser.add_argument(
        "--demo",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="run the live demo in the simulator (100 attempts, twice with "
        "one seed; default: on, off with --quick)",
    )
    parser.add_argument(
        "--speech",
        action=argparse.BooleanOptionalAction,
        default=None,
        help=f"the speech round trip ({SPEECH_SENTENCES} sentences, "
        f"{QUICK_SPEECH_SENTENCES} with --quick; default: on)",
    )
    return parser.parse_args(argv)


@entry_point("reproduce")
def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    for key in args.figures:
        try:
            figure(key)
        except ValueError as error:
            raise InputError(f"--figures: {error}") from None
    out = args.out or workspace.results_dir()
    out.mkdir(parents=True, exist_ok=True)
    runs = args.runs or (QUICK_RUNS if args.quick else FULL_RUNS)
    total = time.perf_counter()
    clock = StageClock()
    # The live demo runs its own simulator and brain and reads nothing the batch stages
    # write: it goes on beside them from the start.
    demo = _Demo(out, clock) if (args.demo if args.demo is not None else not args.quick) else None
    try:
        metrics = _batch_stages(args, out, runs, clock)
    except BaseException:
        if demo is not None:
            demo.stop()
        raise
    if demo is not None:
        with clock.stage("demo_wait"):
            demo.join()
    for name in sorted({s for key in args.figures for s in figure(key).scenarios}):
        metrics.append((f"{name}.n_states", load_scenario(name).n_states, "states"))
    # A run of some figures into the results of a whole one keeps the whole one's time.
    whole = set(args.figures) >= {f.key for f in FIGURES}
    wall_name = "reproduce.wall_s" if whole else "reproduce.figures_wall_s"
    with clock.stage("share_and_report"):
        update_metrics(out / "metrics.csv", metrics)
        write_share(out)
        write_report(out)
    metrics = [
        ("reproduce.runs_per_curve", runs, "runs"),
        ("reproduce.seed", args.seed, ""),
        (wall_name, f"{time.perf_counter() - total:.2f}", "s"),
        *clock.rows(),
    ]
    update_metrics(out / "metrics.csv", metrics)
    print(f"report: {write_report(out)}")  # again, with the stage times
    return 0


if __name__ == "__main__":
    sys.exit(main())
