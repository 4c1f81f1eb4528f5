"""The random-rule benchmark: every learner on scenario files of rules nobody wrote for it.

``rule_benchmark --out results/rule_benchmark`` writes the files of
:mod:`rs_exp.random_rules` (seed 0, 50 files) and plays every method on each (200 runs,
seed 0, one call of the runner, so the blocks of all curves share the cores). Per file and
method it keeps the final mean and its share of the branch oracle (``oracle/ie``, told
which ``when`` branch holds: the files' ``decisive: rule``); per method the mean over the
files and how many reach 0.9 of the oracle; and a Welch test of the first method against
each other over the per-file means. Outputs: ``rule_benchmark.csv``, ``rule_benchmark.md``
and the figure ``rule_benchmark.png``.
"""

from __future__ import annotations

import csv
import io
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from rs_exp.methods import Method
from rs_exp.plotting import plt
from rs_exp.random_rules import write_rule_files
from rs_exp.runner import CurveSpec, run_curves
from rs_util.atomic_files import atomic_output
from rs_util.cli import ArgumentParser, entry_point, positive_int
from rs_util.stats import welch_t_test

ORACLE = "oracle/ie"
METHODS = (
    "symbolic/induced",
    "symbolic/induced+sp",
    "peer/vw",
    "peer/vw_squarecb",
    "symbolic/calibrated",
    "symbolic/dynamic",
    "symbolic/bayes",
)
SHARE = 0.9
"""A file counts as solved at this share of the branch oracle's final mean."""


def run_benchmark(
    files: Sequence[Path], methods: Sequence[str], runs: int, seed: int, jobs: int | None
) -> dict[str, dict[str, float]]:
    """Final mean per method (and the oracle) per file: ``{method: {file: mean}}``."""
    names = [ORACLE, *methods]
    specs = [
        CurveSpec(str(path), Method.parse(name), runs=runs, seed=seed)
        for path in files
        for name in names
    ]
    curves = run_curves(specs, jobs=jobs)
    table: dict[str, dict[str, float]] = {name: {} for name in names}
    for spec, curve in zip(specs, curves, strict=True):
        table[spec.method.name][curve.scenario] = curve.final_mean
    return {_short(name): row for name, row in table.items()}


def summary_rows(table: dict[str, dict[str, float]]) -> list[dict[str, object]]:
    """Per method: mean over the files, files at 0.9 of the oracle, Welch p against the
    first method."""
    oracle = table[_short(ORACLE)]
    files = sorted(oracle)
    methods = [name for name in table if name != _short(ORACLE)]
    first = np.array([table[methods[0]][f] for f in files])
    rows = []
    for name in [_short(ORACLE), *methods]:
        means = np.array([table[name][f] for f in files])
        shares = means / np.array([oracle[f] for f in files])
        p = welch_t_test(first, means).p_value if name not in (methods[0], _short(ORACLE)) else None
        rows.append(
            {
                "method": name,
                "mean": float(means.mean()),
                "share": float(shares.mean()),
                "solved": int((shares >= SHARE).sum()),
                "files": len(files),
                "welch_p": p,
            }
        )
    return rows


def markdown(rows: list[dict[str, object]], runs: int, seed: int) -> str:
    first = rows[1]["method"]
    lines = [
        f"Random-rule benchmark: {rows[0]['files']} files, {runs} runs each, seed {seed}. "
        f"Welch p: {first} against the method, over the per-file final means.",
        "",
        "| method | mean final mean | share of the branch oracle | files at 0.9 of it | Welch p |",
        "|---|---|---|---|---|",
    ]
    for row in rows:
        p = row["welch_p"]
        p_text = "" if p is None else f"{float(p):.2g}"  # type: ignore[arg-type]
        lines.append(
            f"| {row['method']} | {float(row['mean']):.3f} | {float(row['share']):.3f} | "  # type: ignore[arg-type]
            f"{row['solved']}/{row['files']} | {p_text} |"
        )
    return "\n".join(lines) + "\n"


def save_figure(table: dict[str, dict[str, float]], path: Path) -> None:
    """Per file: each learner's final mean (top) and its share of the branch oracle."""
    oracle = table[_short(ORACLE)]
    files = sorted(oracle)
    x = np.arange(len(files))
    figure, axes = plt.subplots(2, 1, figsize=(13.0, 7.0), sharex=True)
    for name, row in table.items():
        means = np.array([row[f] for f in files])
        style = {"color": "black", "linewidth": 1.5} if name == _short(ORACLE) else {}
        axes[0].plot(x, means, marker=".", label=name, **style)
        if name != _short(ORACLE):
            axes[1].plot(x, means / np.array([oracle[f] for f in files]), marker=".", label=name)
    axes[0].set_ylabel("final mean")
    axes[1].set_ylabel("share of the branch oracle")
    axes[1].axhline(SHARE, color="grey", linestyle="--", linewidth=0.8)
    axes[1].set_xticks(x, [f.removeprefix("random_rule_") for f in files], fontsize="x-small")
    axes[1].set_xlabel("rule file")
    for ax in axes:
        ax.set_ylim(0.0, 1.05 if ax is axes[0] else 1.15)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize="x-small", ncol=4, loc="lower left")
    figure.tight_layout()
    with atomic_output(path, "wb") as stream:
        figure.savefig(stream, dpi=110, format="png")
    plt.close(figure)


def write_csv(table: dict[str, dict[str, float]], path: Path) -> None:
    oracle = table[_short(ORACLE)]
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(["file", "method", "final_mean", "oracle_share"])
    for name, row in table.items():
        for file in sorted(row):
            writer.writerow([file, name, f"{row[file]:.4f}", f"{row[file] / oracle[file]:.4f}"])
    with atomic_output(path) as stream:
        stream.write(buffer.getvalue())


def _short(method: str) -> str:
    return Method.parse(method).name


@entry_point("rule_benchmark")
def main(argv: list[str]) -> int:
    parser = ArgumentParser(prog="rule_benchmark", description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="folder of the rule files and results")
    parser.add_argument("--files", type=positive_int, default=50)
    parser.add_argument("--runs", type=positive_int, default=200)
    parser.add_argument("--seed", type=int, default=0, help="of the rule files and the runs")
    parser.add_argument("--jobs", type=positive_int, default=None)
    parser.add_argument(
        "--methods", default=",".join(METHODS), help="';'-separated methods (the first is tested)"
    )
    args = parser.parse_args(argv)
    out = Path(args.out)
    methods = [m for m in args.methods.split(";") if m] if ";" in args.methods else None
    if methods is None:
        methods = [m for m in args.methods.split(",") if m]
    files = write_rule_files(out / "rules", args.files, args.seed)
    table = run_benchmark(files, methods, args.runs, args.seed, args.jobs)
    write_csv(table, out / "rule_benchmark.csv")
    save_figure(table, out / "rule_benchmark.png")
    text = markdown(summary_rows(table), args.runs, args.seed)
    with atomic_output(out / "rule_benchmark.md") as stream:
        stream.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
