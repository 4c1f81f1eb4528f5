"""``REPORT.md``: every reproduced figure with its numbers beside the thesis's (SPEC 10).

The report is rendered from the files in the results folder (``summary.csv``,
``metrics.csv``, ``<figure>.png``, ``<figure>/welch.csv``), so figures run at different
times end up in one report, in the order of :data:`rs_exp.figures.FIGURES`.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable
from pathlib import Path

from rs_exp.figures import FIGURES, ORACLE_METHOD, FigureSpec
from rs_exp.oracle_share import CSV_NAME, PNG_NAME, share_table
from rs_exp.results_io import read_rows
from rs_exp.stages import stage_table
from rs_util.atomic_files import atomic_output

NOTES = """\
## Choices behind these numbers

- Performance of an attempt is 1 if the designated best solution was chosen (thesis 3.7);
  learning uses the simulated rewards of 3.8.1 (`rs_exp/config/rewards.yaml`).
- Final mean = mean of attempts 181-200 over all runs; AUC = mean over all attempts.
  Bands in the plots are 95% confidence intervals of the mean over runs.
- Each attempt draws one of the scenario's dataset situations uniformly (the randomised
  order of the recorded dataset, 3.8). In scenarios 1 and 2 "nothing" therefore has 60 of
  780 situations (7.7% of the attempts); scenario 3 draws from all 2340.
- Scenario 3's state is the full scene. The seeded situation plan has per blocking
  configuration 60 situations without distractors and 60 distractor scenes (uniform
  draws from all valid distractor sets) recorded twice; it gives the state count in the
  metrics table, against the thesis's 741 (= 13 x 57, which is what 60 such draws yield).
- Naive(N) picks uniformly at random for a run's first N attempts, then only exploits
  (SPEC 5), updating the means of what it exploits; the figure *naive-learning* shows the
  variant whose means freeze after training.
- All runs are seeded: `SeedSequence(seed)` is split into blocks of 250 runs, so the same
  seed gives the same curves whatever the number of processes.
"""


@dataclasses.dataclass(frozen=True)
class Target:
    """A measurement with a target: the sum of ``metrics`` within [low, high]; with a
    ``baseline`` metric, ``low`` is that metric's value."""

    metrics: tuple[str, ...]
    text: str
    low: float = 0.0
    high: float = float("inf")
    baseline: str | None = None


TARGETS: tuple[Target, ...] = (
    Target(("perception.exact_match",), "thesis 7.7: 0.71", low=0.71),
    Target(("perception.ms_per_frame",), "one 640 x 480 frame, one core: at most 33 ms", high=33.0),
    Target(("perception.speedup_vs_plain_region_growing",), "at least 3", low=3.0),
    Target(
        ("perception.benchmark_exact_match",),
        "at least the plain pipeline's",
        baseline="perception.benchmark_exact_match_plain",
    ),
    Target(
        ("perception.training_s", "perception.evaluation_s"),
        "3060 frames on all cores (2): at most 60 s",
        high=60.0,
    ),
    Target(("perception.node_fps",), "30 Hz input for 60 s, one core: at least 25", low=25.0),
    Target(("perception.node_latency_p95_ms",), "stamp to symbols: at most 100 ms", high=100.0),
    Target(
        ("perception.node_rss_growth",), "resident memory, end / start - 1: within 10 %", high=0.1
    ),
    Target(("perception.real_recall",), "mOSD test, IoU >= 0.5: at least 0.8", low=0.8),
    Target(("perception.real_under_segmentation",), "mOSD test: at most 5 %", high=0.05),
    Target(("perception.real_ms_per_frame",), "640 x 480 Kinect, one core: 33 ms", high=33.0),
    Target(("non_symbolic.decision_ms",), "10,000 experiences: at most 2 ms", high=2.0),
    Target(
        ("non_symbolic.discovery.decision_ms",),
        "discovered states, 10,000 experiences: at most 2 ms",
        high=2.0,
    ),
    Target(
        ("non_symbolic.discovery.features_ms",),
        "hue x depth of one 640 x 480 snapshot: at most 10 ms",
        high=10.0,
    ),
    Target(
        ("non_symbolic.views.decision_ms",),
        "views, 10,000 experiences: at most 2 ms",
        high=2.0,
    ),
    Target(
        ("non_symbolic.views.features_ms",),
        "hue x depth of one 640 x 480 snapshot: at most 10 ms",
        high=10.0,
    ),
    Target(("fig5.3.wall_s", "fig5.4.wall_s"), "at most 180 s on 2 cores", high=180.0),
    Target(("symbolic.decision_ms",), "at most 2 ms", high=2.0),
    Target(
        ("brain.crash_false_experiences",),
        "20 kills of the brain: none the world did not cause",
        high=0.0,
    ),
    Target(("brain.crash_lost",), "20 kills of the brain: none it heard lost", high=0.0),
    Target(
        ("brain.disk_full_lost", "brain.deleted_lost"),
        "kills of the brain while its store's disk is full or the store deleted: none lost",
        high=0.0,
    ),
    Target(
        ("brain.disk_full_false_experiences", "brain.deleted_false_experiences"),
        "the same kills: none false",
        high=0.0,
    ),
    Target(("symbolic.calibrated.decision_ms",), "at most 2 ms", high=2.0),
    Target(("speech.clean.held_out_sentence_accuracy",), "at least 0.9", low=0.9),
    Target(("speech.clean.held_out_wer",), "at most 0.05", high=0.05),
    Target(("speech.clean.sentence_accuracy",), "at least 0.9", low=0.9),
    Target(("speech.clean.wer",), "at most 0.05", high=0.05),
    Target(("speech.synthesis_ms",), "a sentence: at most 300 ms", high=300.0),
    Target(("speech.recognise_3s_ms",), "a 3 s utterance, one core: at most 1000 ms", high=1000.0),
)


def _targets(metrics: list[dict]) -> list[str]:
    values = {m["name"]: m["value"] for m in metrics}
    lines = []
    for target in TARGETS:
        needed = (*target.metrics, *filter(None, [target.baseline]))
        if any(name not in values for name in needed):
            continue
        value = sum(float(values[name]) for name in target.metrics)
        low = float(values[target.baseline]) if target.baseline else target.low
        met = "yes" if low <= value <= target.high else "**no**"
        lines.append(f"| {' + '.join(target.metrics)} | {value:.3f} | {target.text} | {met} |")
    if not lines:
        return []
    return [
        "## Measurements against their targets",
        "",
        "| metric | value | target | met |",
        "|---|---|---|---|",
        *lines,
        "",
    ]


def _fmt(value: str, digits: int = 3) -> str:
    try:
        return f"{float(value):.{digits}f}"
    except ValueError:
        return value


def _figure_section(spec: FigureSpec, summary: list[dict], out: Path) -> list[str]:
    rows = [row for row in summary if row["figure"] == spec.key]
    if not rows:
        return []
    lines = [f"## {spec.title}", "", f"![{spec.key}]({spec.key}.png)", ""]
    if spec.note:
        lines += [spec.note, ""]
    claims = {(c.scenario, c.method): c for c in spec.claims}
    lines += [
        "| scenario | method | final mean | AUC | runs x attempts | thesis | agrees |",
        "|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        claim = claims.get((row["scenario"], row["method"]))
        thesis, agrees = ("", "")
        if claim is not None:
            thesis = claim.thesis
            agrees = "yes" if claim.agrees(float(row["final_mean"])) else "**no**"
        lines.append(
            f"| {row['scenario']} | {row['method']} | {_fmt(row['final_mean'])} | "
            f"{_fmt(row['auc'])} | {row['runs']} x {row['attempts']} | {thesis} | "
            f"{agrees} |"
        )
    learned = out / spec.key / "learned_rules.md"
    if spec.shows_learned_rules and learned.is_file():
        lines += ["", learned.read_text(encoding="utf-8").rstrip()]
    welch = read_rows(out / spec.key / "welch.csv")
    if welch:
        lines += [
            "",
            f"Welch's t-test of the per-run final means against `{spec.reference}`:",
            "",
            "| scenario | method | mean | reference mean | t | p |",
            "|---|---|---|---|---|---|",
        ]
        for row in welch:
            lines.append(
                f"| {row['scenario']} | {row['method']} | {_fmt(row['mean'])} | "
                f"{_fmt(row['reference_mean'])} | {_fmt(row['t'], 2)} | "
                f"{float(row['p']):.2g} |"
            )
    return lines + [""]


def _share_section(out: Path) -> list[str]:
    rows = read_rows(out / CSV_NAME)
    if not rows:
        return []
    methods, scenarios, table = share_table(rows)
    finals = {(r["scenario"], r["method"]): r["final_mean"] for r in rows}
    oracle = {r["scenario"]: r["oracle_final_mean"] for r in rows}
    lines = [
        "## Share of the oracle",
        "",
        f"Every learner's final mean divided by the oracle's (`{ORACLE_METHOD}`, figure "
        "*oracle*) on the same scenario: 1 is as good as being told the decisive state. "
        f"Cells give the final mean and, in brackets, the share (`{CSV_NAME}`).",
        "",
        f"![oracle share]({PNG_NAME})",
        "",
        "| method | " + " | ".join(scenarios) + " |",
        "|---|" + "---|" * len(scenarios),
        f"| {ORACLE_METHOD} | " + " | ".join(_fmt(oracle[s]) for s in scenarios) + " |",
    ]
    for i, method in enumerate(methods):
        cells = [
            f"{_fmt(finals[(s, method)])} ({table[i, j]:.0%})" if (s, method) in finals else ""
            for j, s in enumerate(scenarios)
        ]
        lines.append(f"| {method} | " + " | ".join(cells) + " |")
    return lines + [""]


GALLERIES: tuple[tuple[str, str, str], ...] = (
    (
        "Live demo in the simulator",
        "live_demo/frames/attempt_00[12]_*.png",
        "The first failures of the live demo run (`python -m rs_exp.live_demo`): the robot's "
        "colour view, a top view and a side view, as thesis figure 7.4 (a), (b), (d). The "
        "`demo.*` metrics (at the end) are that run's.",
    ),
    (
        "Symbol perception",
        "perception/*.png",
        "Failure situations spread over the dataset: the surfaces of region growing coloured "
        "by the concept they match (orange ball, blue box, green person; pale: matched but "
        "not enough for a concept, grey: background) on the depth image, each perceived "
        "concept labelled, the perceived sentence beneath with the true one, as thesis "
        "figure 7.4 (c); and the confusion matrices of the evaluation on all failures (7.7).",
    ),
)
"""Pictures the report shows when the main job made them: (title, glob in out, text)."""


def _gallery(out: Path) -> list[str]:
    lines: list[str] = []
    for title, pattern, text in GALLERIES:
        pictures = sorted(out.glob(pattern))
        if pictures:
            lines += [f"## {title}", "", text, ""]
            lines += [f"![{p.stem}]({p.relative_to(out).as_posix()})" for p in pictures]
            lines.append("")
    return lines


def _rule_benchmark_section(out: Path) -> list[str]:
    """The random-rule benchmark (``rule_benchmark --out <results>/rule_benchmark``), when
    it was run: its table and its figure."""
    table = out / "rule_benchmark" / "rule_benchmark.md"
    if not table.is_file():
        return []
    return [
        "## Random-rule benchmark",
        "",
        "Rules nobody wrote a representation for (`rs_exp.random_rules`); the oracle is told "
        "which branch holds (`decisive: rule`). Made by `rosrun rs_exp rule_benchmark`.",
        "",
        table.read_text(encoding="utf-8").rstrip(),
        "",
        "![random-rule benchmark](rule_benchmark/rule_benchmark.png)",
        "",
    ]


def _speech_section(out: Path) -> list[str]:
    """The confusions of the speech round trip (``speech/confusions.csv``)."""
    trials = read_rows(out / "speech" / "round_trip.csv")
    if not trials:
        return []
    lines = [
        "## Speech round trip",
        "",
        "espeak-ng says sentences drawn from the grammar (made from the ontology; the first "
        "half tuned the voice, the second is held out), "
        "pocketsphinx hears them in grammar mode, clean and with white noise at 10 dB SNR "
        "(`rs_speech/src/rs_speech/round_trip.py`). The `speech.*` metrics (at the end) are its "
        "sentence accuracy and word error rate; the words confused, most frequent first "
        '("" is a word missed or added):',
        "",
        "| condition | said | heard | count |",
        "|---|---|---|---|",
    ]
    confusions = read_rows(out / "speech" / "confusions.csv")
    for condition in dict.fromkeys(row["condition"] for row in trials):
        rows = [r for r in confusions if r["condition"] == condition][:15]
        if not rows:
            lines.append(f"| {condition} | (none) | | 0 |")
        lines += [f"| {condition} | {r['said']} | {r['heard']} | {r['count']} |" for r in rows]
    return lines + [""]


@dataclasses.dataclass(frozen=True)
class Results:
    """What the report is rendered from: the results folder and its tables."""

    out: Path
    summary: list[dict[str, str]]
    metrics: list[dict[str, str]]


def _opening(results: Results) -> list[str]:
    """One screen: the share of the oracle at a glance and each thesis claim against ours."""
    lines = [
        "# Reproduction report",
        "",
        "Generated by `rosrun rs_exp reproduce` (`rs_exp/src/rs_exp/reproduce.py`); "
        "re-run it to refresh. Numbers in **bold** disagree with the thesis.",
        "",
    ]
    if (results.out / PNG_NAME).is_file():
        lines += [
            "Every learner's final mean as a share of the oracle's (section *Share of the "
            "oracle*):",
            "",
            f"![oracle share]({PNG_NAME})",
            "",
        ]
    claims = _claim_rows(results.summary)
    if claims:
        agreeing = sum(row.endswith("| yes |") for row in claims)
        lines += [
            f"## The thesis's claims against ours: {agreeing} of {len(claims)} agree",
            "",
            "| figure | scenario | method | thesis | ours (final mean) | agrees |",
            "|---|---|---|---|---|---|",
            *claims,
            "",
        ]
    return lines


def _claim_rows(summary: list[dict[str, str]]) -> list[str]:
    """A table row per thesis claim of a figure in ``summary``, in the figures' order."""
    rows = []
    for spec in FIGURES:
        finals = {
            (r["scenario"], r["method"]): float(r["final_mean"])
            for r in summary
            if r["figure"] == spec.key
        }
        for claim in spec.claims:
            final = finals.get((claim.scenario, claim.method))
            if final is None:
                continue
            agrees = "yes" if claim.agrees(final) else "**no**"
            ours = f"{final:.3f}" if claim.agrees(final) else f"**{final:.3f}**"
            rows.append(
                f"| [{spec.key}](#{_anchor(spec.title)}) | {claim.scenario} | {claim.method} | "
                f"{claim.thesis} | {ours} | {agrees} |"
            )
    return rows


def _anchor(title: str) -> str:
    """The link anchor Markdown renderers give a heading."""
    kept = "".join(c for c in title.lower() if c.isalnum() or c in " -_")
    return kept.replace(" ", "-")


def _figures(results: Results) -> list[str]:
    lines: list[str] = []
    for spec in FIGURES:
        lines += _figure_section(spec, results.summary, results.out)
    return lines


def _measurements(results: Results) -> list[str]:
    """The end: the time of each stage of the main job, the measurements against their
    targets and every metric."""
    if not results.metrics:
        return []
    lines = _stage_section(results.metrics) + _targets(results.metrics)
    lines += ["## Metrics", "", "| name | value | unit |", "|---|---|---|"]
    lines += [f"| {m['name']} | {m['value']} | {m['unit']} |" for m in results.metrics]
    return lines + [""]


def _stage_section(metrics: list[dict[str, str]]) -> list[str]:
    table = stage_table({m["name"]: m["value"] for m in metrics})
    if not table:
        return []
    lines = [
        "## Stages of the main job",
        "",
        "Wall and CPU time of each stage of the last run (`reproduce.stage_*`; the CPU time "
        "of this process and its workers, so more than the wall time when the stage used "
        "several cores; the live demo runs beside the other stages, and `demo_wait` is how "
        "long the job waited for it at the end).",
        "",
        "| stage | wall s | CPU s |",
        "|---|---|---|",
    ]
    for stage, wall, cpu in table:
        lines.append(f"| {stage} | {wall:.1f} | {'' if cpu is None else f'{cpu:.1f}'} |")
    return lines + [""]


Section = Callable[[Results], list[str]]

SECTIONS: tuple[Section, ...] = (
    _opening,
    _figures,
    lambda results: _share_section(results.out),
    lambda results: _speech_section(results.out),
    lambda results: _rule_benchmark_section(results.out),
    lambda results: _gallery(results.out),
    lambda results: [NOTES],
    _measurements,
)
"""The report's sections in order: each renders its lines from the results (none when its
results are missing). The opening screen first, the long tables at the end."""


def render_report(out: str | os.PathLike) -> str:
    """The Markdown report of everything in the results folder ``out``."""
    out = Path(out)
    results = Results(out, read_rows(out / "summary.csv"), read_rows(out / "metrics.csv"))
    lines: list[str] = []
    for section in SECTIONS:
        lines += section(results)
    return "\n".join(lines)


def write_report(out: str | os.PathLike) -> Path:
    """Write ``REPORT.md`` into ``out``; returns its path."""
    path = Path(out) / "REPORT.md"
    text = render_report(out)
    with atomic_output(path, encoding="utf-8") as stream:
        stream.write(text)
    return path
