#!/usr/bin/python3
"""Measure how well the non-symbolic recoverer's features separate the dataset's states.

For a situation-feature matrix (default: the main job's
``data/features/situation_features.npy``; ``--dataset facing`` for
``data/features/situation_features_facing.npy``) it prints:

- **1-NN**: the share of a scenario's situations whose nearest other situation (Euclidean,
  5.2) has the same ground-truth state (scenario 1: the blocking type; scenario 2: type and
  colour; scenario 3: the blocking type among all 2340, distractors included);
- **own share**: over ``--runs`` runs of the incremental scenario with dynamic k, the share
  of the selected experiences that belong to the failure's own state, by how many
  experiences of its own the state has stored (< 10, 10-40, 40+), and how often decisions
  whose selection is more than 90% the state's own pick the best solution;
- **fig 5.4 in brief**: dynamic k, k = 10, 50, N over the same 250 incremental runs
  (``rs_exp.batches.run_non_symbolic_batch``), final means and the own share of their late
  selections;
- **purity per feature set**: the 1-NN and 20-NN same-state shares of every feature set
  whose file the workspace holds (``grid450``; ``hue_depth``, heading-invariant;
  ``hue_depth_doorway``, also what stands in front of the doorway, and its views), on
  scenario 1 (type), scenario 2 (type, colour) and all 2340 by the decisive (type, colour);
- with ``--curves``, figures 5.3 (scenarios 1 and 3) and 5.4 at ``--runs`` runs through the
  experiment runner, with the seeds ``reproduce`` uses: final means and Welch's p of
  dynamic k against each fixed k, and of non-symbolic against ground truth; then every
  method (``non_symbolic/views``, ``non_symbolic/discovery``, the faithful
  ``non_symbolic/dynamic``, fixed k, ground truth and the oracle) on the incremental
  scenario and scenarios 1-3, on the same seeds, with Welch's p of ``non_symbolic/views``
  against each;
- with ``--ablation``, what the views recoverer's features and rule each add (incremental,
  scenario 3).

Two diagnostics: ``--ideal SIGMA`` replaces the features by ideal ones (the one-hot of the
blocking type plus Gaussian noise of SIGMA per value: every state one tight cluster), which
bounds what appendix A and the exploration can do whatever the sensor; ``--entrance west``
(south, east) redraws every failure of the brief figure 5.4 among the situations of its
state recorded at that entrance only, as if the dataset had one entrance.

Run from the workspace root with the devel space sourced::

    .venv/bin/python tools/measure_non_symbolic.py --dataset facing --curves --jobs 1
    .venv/bin/python tools/measure_non_symbolic.py --ideal 0.01
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.non_symbolic.config import load_non_symbolic_config
from rs_behavior_recovery.non_symbolic.features import N_FEATURES
from rs_behavior_recovery.non_symbolic.situations import SituationDistances
from rs_behavior_recovery.non_symbolic.views import View, view_features
from rs_exp import workspace
from rs_exp.batches import run_non_symbolic_batch
from rs_exp.dataset import DatasetIndex
from rs_exp.dataset.plan import ENTRANCES
from rs_exp.methods import Method
from rs_exp.runner import CurveSpec, run_curves
from rs_exp.scenario import load_scenario
from rs_util.cli import ArgumentParser, entry_point, non_negative_int, positive_int
from rs_util.concepts import NOTHING, ConceptType
from rs_util.stats import welch_t_test

OWN_BUCKETS = ((0, 10), (10, 40), (40, None))
"""Own experiences stored: [0, 10), [10, 40), 40 or more."""


def nearest_same_state(
    distances: SituationDistances, scenario_name: str, label=None, n: int = 1
) -> float:
    """Share of the ``n`` nearest other situations that have the same state, over the
    scenario's situations (``n = 1``: the 1-NN rate)."""
    scenario = load_scenario(scenario_name)
    pool = np.array([s.index for s in scenario.pool])
    label = label or scenario.label_of
    labels = np.array([label(s) for s in scenario.pool])
    table = distances.rows(pool)[:, pool]
    np.fill_diagonal(table, np.inf)
    nearest = np.argsort(table, axis=1, kind="stable")[:, :n]
    return float((labels[nearest] == labels[:, None]).mean())


def incremental_runs(
    distances: SituationDistances,
    runs: int,
    seed: int,
    presets,
    places=None,
    entrance: str | None = None,
) -> dict:
    """``run_non_symbolic_batch`` of each preset over the same incremental runs; with
    ``entrance``, every failure redrawn among its state's situations recorded there
    (``places``: the entrance of each situation, from the dataset's index)."""
    scenario = load_scenario("incremental")
    failures = scenario.draw_runs(runs, np.random.default_rng(seed))
    situation = failures.situation
    if entrance is not None:
        situation = situation.copy()
        rng = np.random.default_rng([seed, 1])
        states = np.array([scenario.labels.index(scenario.label_of(s)) for s in scenario.pool])
        index = np.array([s.index for s in scenario.pool])
        here = np.array([places[i] == entrance for i in index])
        for state in range(scenario.n_states):
            chosen = failures.state == state
            situation[chosen] = rng.choice(index[here & (states == state)], chosen.sum())
    return {
        preset: run_non_symbolic_batch(
            distances,
            situation,
            failures.best,
            failures.state,
            load_non_symbolic_config(method_config(f"non_symbolic/{preset}")),
            seed,
        )
        for preset in presets
    }


def own_share(result, late: int) -> dict:
    """The own share of a batch's selections, by how many own experiences were stored."""
    share, stored = result.own_share, result.own_stored
    out = {}
    for low, high in OWN_BUCKETS:
        inside = (stored >= low) & (stored < (high if high is not None else np.inf))
        inside &= np.isfinite(share)
        name = f"{low}-{high}" if high is not None else f"{low}+"
        out[name] = (float(share[inside].mean()), int(inside.sum()))
    pure = np.isfinite(share) & (share > 0.9) & (stored >= 1)
    out["best_when_own>0.9"] = (float(result.performance[pure].mean()), int(pure.sum()))
    out["median_k_late"] = float(np.median(result.k[:, -late:]))
    return out


BRIEF_PRESETS = ("dynamic", "k10", "k50", "kN")


def brief_figure_5_4(results: dict, runs: int, late: int, entrance: str | None) -> None:
    """Dynamic k against the fixed k over the same incremental runs."""
    where = f" at the {entrance} entrance only" if entrance else ""
    print(
        f"fig5.4 in brief ({runs} runs{where}): "
        + ", ".join(
            f"{preset} {r.performance[:, -20:].mean():.3f} (own share late "
            f"{np.nanmean(r.own_share[:, -late:]):.2f}, median k {np.median(r.k[:, -late:]):.0f})"
            for preset, r in results.items()
        )
    )


def ideal_features(sigma: float, seed: int) -> np.ndarray:
    """One-hot of the blocking type (nothing, ball, box, person) plus noise: (2340, 450)."""
    from rs_exp.situations import build_situations

    rng = np.random.default_rng(seed)
    situations = build_situations()
    features = rng.normal(0.0, sigma, (len(situations), N_FEATURES))
    kinds = [NOTHING, *(kind.value for kind in ConceptType)]
    label = load_scenario("scenario1").label_of
    for situation in situations:
        features[situation.index, kinds.index(label(situation))] += 1.0
    return features


def curves(features: str, runs: int, seed: int, jobs: int, extra: str = "") -> None:
    """Figures 5.3 (scenarios 1, 3) and 5.4 through the runner; final means and Welch."""
    suffix = f",situation_features={features}{extra}"
    dynamic = Method("non_symbolic", "dynamic" + suffix)
    fixed = [Method("non_symbolic", f"{k}{suffix}") for k in ("k10", "k50", "kN")]
    truth = Method("ground_truth", "egreedy")
    specs = [CurveSpec("incremental", m, runs=runs, seed=seed) for m in [dynamic, *fixed]]
    specs += [
        CurveSpec(s, m, runs=runs, seed=seed)
        for s in ("scenario1", "scenario3")
        for m in (dynamic, truth)
    ]
    done = run_curves(specs, jobs=jobs, progress=False)
    by_key = {(c.scenario, spec.method): c for c, spec in zip(done, specs, strict=True)}
    reference = by_key["incremental", dynamic]
    print(f"fig5.4 incremental: dynamic final {reference.final_mean:.3f} (auc {reference.auc:.3f})")
    for method in fixed:
        curve = by_key["incremental", method]
        test = welch_t_test(reference.final_means, curve.final_means)
        print(
            f"  {method.exploration.split(',')[0]:<4} final {curve.final_mean:.3f} "
            f"(auc {curve.auc:.3f}); dynamic - it {test.mean_a - test.mean_b:+.3f}, "
            f"Welch t {test.statistic:.2f}, p {test.p_value:.3g}"
        )
    for scenario in ("scenario1", "scenario3"):
        ours, gt = by_key[scenario, dynamic], by_key[scenario, truth]
        test = welch_t_test(ours.final_means, gt.final_means)
        print(
            f"fig5.3 {scenario}: non-symbolic {ours.final_mean:.3f}, ground truth "
            f"{gt.final_mean:.3f}, Welch t {test.statistic:.2f}, p {test.p_value:.3g}"
        )


FEATURE_SETS = ("grid450", "hue_depth", "hue_depth_doorway")
VIEW_PURITY = ("hue", "near_hue", "door_hue", "door_near_hue")
"""Views of ``hue_depth_doorway`` whose purity is printed as well (``non_symbolic/views``)."""


def decisive_label(situation) -> str:
    """Scenario 3's decisive state: the blocking concept's colour and type, or nothing."""
    blocking = situation.blocking
    return NOTHING if blocking is None else f"{blocking.colour.value}-{blocking.type.value}"


def feature_set_purity(variant: str | None) -> None:
    """1-NN and 20-NN same-state shares of each feature set the workspace holds."""
    for kind in FEATURE_SETS:
        path = workspace.situation_features_path(variant, kind)
        if not path.is_file():
            print(f"purity {kind}: no {path} (rosrun rs_exp situation_features --features {kind})")
            continue
        matrix = np.load(path)
        print(f"purity {kind} ({matrix.shape[1]} values), 1-NN / 20-NN: {purity(matrix)}")
        if kind == "hue_depth_doorway":
            for name in VIEW_PURITY:
                view = view_features(matrix, View(name), 4, blocks=2)
                print(f"  view {name} ({view.shape[1]} values): {purity(view)}")


def purity(matrix: np.ndarray) -> str:
    """The 1-NN and 20-NN same-state shares of a feature matrix on scenarios 1, 2 and all
    2340 situations by the decisive (type, colour)."""
    distances = SituationDistances(matrix, matrix.shape[1])
    cells = []
    for name, scenario, label in (
        ("scenario1", "scenario1", None),
        ("scenario2", "scenario2", None),
        ("all/decisive", "scenario3", decisive_label),
    ):
        one = nearest_same_state(distances, scenario, label)
        twenty = nearest_same_state(distances, scenario, label, n=20)
        cells.append(f"{name} {one:.3f} / {twenty:.3f}")
    return ", ".join(cells)


EVERY_METHOD = (
    "non_symbolic/views",
    "non_symbolic/discovery",
    "non_symbolic/dynamic",
    "non_symbolic/k10",
    "non_symbolic/k50",
    "non_symbolic/kN",
    "ground_truth/egreedy",
    "oracle/ie",
)


def every_method(runs: int, seed: int, jobs: int) -> None:
    """Every method on the incremental scenario and scenarios 1-3, on the same seeds."""
    scenarios = ("incremental", "scenario1", "scenario2", "scenario3")
    specs = [
        CurveSpec(s, Method.parse(m), runs=runs, seed=seed) for s in scenarios for m in EVERY_METHOD
    ]
    done = run_curves(specs, jobs=jobs, progress=False)
    by_key = {(spec.scenario, spec.method.name): c for c, spec in zip(done, specs, strict=True)}
    for scenario in scenarios:
        ours = by_key[scenario, EVERY_METHOD[0]]
        oracle = by_key[scenario, "oracle/ie"].final_mean
        print(f"{scenario} ({runs} runs): {EVERY_METHOD[0]} {ours.final_mean:.3f}")
        for method in EVERY_METHOD[1:]:
            curve = by_key[scenario, method]
            test = welch_t_test(ours.final_means, curve.final_means)
            print(
                f"  {method:<22} {curve.final_mean:.3f} (share of oracle "
                f"{curve.final_mean / oracle:.2f}); views - it "
                f"{test.mean_a - test.mean_b:+.3f}, p {test.p_value:.3g}"
            )
        print(f"  share of oracle of {EVERY_METHOD[0]}: {ours.final_mean / oracle:.2f}")


ABLATION = (
    ("both: views", "non_symbolic/views"),
    ("new features, appendix A", "non_symbolic/dynamic,features.kind=hue_depth_doorway"),
    (
        "old features, the views rule",
        "non_symbolic/views,features.kind=hue_depth,views=hue+near_hue",
    ),
    ("neither: the faithful dynamic k", "non_symbolic/dynamic"),
)
"""What each part of ``non_symbolic/views`` adds: its features (``hue_depth_doorway``) and
its rule (views of discovered states), each with the other part replaced by the one
before it (appendix A; the whole-snapshot ``hue_depth`` vector and its views)."""


def ablation(runs: int, seed: int, jobs: int) -> None:
    """The ablation rows on the incremental scenario and scenario 3, on the same seeds."""
    scenarios = ("incremental", "scenario3")
    specs = [
        CurveSpec(s, Method.parse(m), runs=runs, seed=seed) for s in scenarios for _, m in ABLATION
    ]
    done = iter(run_curves(specs, jobs=jobs, progress=False))
    for scenario in scenarios:
        curves_here = [next(done) for _ in ABLATION]
        print(f"ablation {scenario} ({runs} runs):")
        for (name, method), curve in zip(ABLATION, curves_here, strict=True):
            test = welch_t_test(curves_here[0].final_means, curve.final_means)
            print(
                f"  {name:<34} {curve.final_mean:.3f}  ({method}; views - it p {test.p_value:.3g})"
            )


@entry_point("measure_non_symbolic")
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="measure_non_symbolic", description=__doc__.split("\n\n")[0])
    parser.add_argument("--features", default=None, help="a (2340, 450) .npy feature matrix")
    parser.add_argument(
        "--dataset",
        default=None,
        help="a dataset variant of the workspace, e.g. facing (its features)",
    )
    parser.add_argument("--runs", type=positive_int, default=1000)
    parser.add_argument("--seed", type=non_negative_int, default=0)
    parser.add_argument("--jobs", type=positive_int, default=1)
    parser.add_argument(
        "--preset", default="dynamic", help="non-symbolic preset of the own-share measurement"
    )
    parser.add_argument(
        "--extra",
        default="",
        help="overrides appended to every non-symbolic curve, e.g. ,window=16",
    )
    parser.add_argument("--curves", action="store_true", help="also run figures 5.3 and 5.4")
    parser.add_argument(
        "--ablation", action="store_true", help="also the ablation of non_symbolic/views"
    )
    parser.add_argument(
        "--ideal",
        type=float,
        default=None,
        metavar="SIGMA",
        help="ideal features instead: blocking type one-hot + N(0, SIGMA)",
    )
    parser.add_argument(
        "--entrance",
        choices=[p.value for p in ENTRANCES],
        default=None,
        help="brief figure 5.4 with the failures of one entrance only",
    )
    args = parser.parse_args(argv)
    if args.ideal is not None:
        features = str(
            Path(tempfile.gettempdir()) / f"ideal_features_{args.ideal:g}_seed{args.seed}.npy"
        )
        np.save(features, ideal_features(args.ideal, args.seed))
    else:
        features = args.features or str(workspace.situation_features_path(args.dataset))
    distances = SituationDistances(np.load(features))
    print(f"features {features}: {distances.features.shape}")
    print(
        "1-NN same state: "
        f"scenario1 (type) {nearest_same_state(distances, 'scenario1'):.3f}, "
        f"scenario2 (type, colour) {nearest_same_state(distances, 'scenario2'):.3f}, "
        "all 2340 (blocking type) "
        f"{nearest_same_state(distances, 'scenario3', load_scenario('scenario1').label_of):.3f}; "
        f"of the 20 nearest, scenario 1: {nearest_same_state(distances, 'scenario1', n=20):.3f}"
    )
    runs, late = min(args.runs, 250), load_scenario("incremental").introduce_every
    places = None
    if args.entrance is not None:
        entries = DatasetIndex.read(workspace.dataset_dir(args.dataset)).entries
        places = {e.index: e.truth.place for e in entries if e.kind == "failure"}
    presets = [p + args.extra for p in BRIEF_PRESETS]
    results = dict(
        zip(
            BRIEF_PRESETS,
            incremental_runs(distances, runs, args.seed, presets, places, args.entrance).values(),
            strict=True,
        )
    )
    shared = args.preset == "dynamic" and args.entrance is None
    reference = (
        results["dynamic"]
        if shared
        else next(
            iter(incremental_runs(distances, runs, args.seed, [args.preset + args.extra]).values())
        )
    )
    shares = own_share(reference, late)
    print(
        "own share of dynamic k's selection (incremental), by own experiences stored: "
        + ", ".join(
            f"{name}: {shares[name][0]:.3f} ({shares[name][1]} decisions)"
            for name in shares
            if name[0].isdigit()
        )
    )
    best, n = shares["best_when_own>0.9"]
    print(
        f"decisions with > 90% own experiences pick the best {best:.3f} ({n} decisions); "
        f"median k over the last {late} attempts {shares['median_k_late']:.0f}"
    )
    brief_figure_5_4(results, runs, late, args.entrance)
    feature_set_purity(args.dataset)
    if args.curves:
        curves(features, args.runs, args.seed, args.jobs, args.extra)
        every_method(args.runs, args.seed, args.jobs)
    if args.ablation:
        ablation(args.runs, args.seed, args.jobs)
    return 0


if __name__ == "__main__":
    sys.exit(main())
