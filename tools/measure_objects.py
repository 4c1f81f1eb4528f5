"""Measure ``non_symbolic/objects``: learning curves beside ``views`` and the oracle, and the
states it discovers against the scenario's decisive states.

::

    .venv/bin/python tools/measure_objects.py --runs 1000 --seed 0          # curves
    .venv/bin/python tools/measure_objects.py --runs 200 --states           # states found
    .venv/bin/python tools/measure_objects.py --methods non_symbolic/objects,bandwidth=0.2

Curves run through the experiment runner with ``reproduce``'s seeding (``--seed``); Welch's
t-test compares each method's final means with the first method's (``--against``). With
``--states`` the learners are driven by the runner's loop (``rs_exp.runner.play``) and, per
run, the discovered states of the deciding view at the end are counted beside the
decisive states the run met, with their purity (the share of a discovered state's
failures that have its most common decisive state) and the kinds of the late wrong
choices.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from rs_exp.learners import make_batch_learner
from rs_exp.methods import Method
from rs_exp.reward import RewardModel
from rs_exp.runner import CurveSpec, first_block_seeds, run_curves
from rs_exp.scenario import load_scenario
from rs_util.stats import welch_t_test

SCENARIOS = ("incremental", "scenario1", "scenario2", "scenario3", "location", "distance")
METHODS = ("non_symbolic/objects", "non_symbolic/views", "oracle/ie")


def curves(args: argparse.Namespace) -> None:
    methods = [Method.parse(m) for m in args.methods]
    specs = [
        CurveSpec(s, m, runs=args.runs, seed=args.seed) for s in args.scenarios for m in methods
    ]
    done = iter(run_curves(specs, jobs=args.jobs, progress=False))
    print(f"final means, {args.runs} runs, seed {args.seed}; Welch p against {args.methods[0]}")
    for scenario in args.scenarios:
        here = [next(done) for _ in methods]
        cells = [f"{here[0].final_mean:.3f}"]
        for curve in here[1:]:
            test = welch_t_test(here[0].final_means, curve.final_means)
            cells.append(f"{curve.final_mean:.3f} (p {test.p_value:.1g})")
        oracle = here[-1].final_mean
        share = here[0].final_mean / oracle if oracle else float("nan")
        print(f"{scenario:12s} " + " | ".join(cells) + f" | share of last {share:.2f}", flush=True)


def states(args: argparse.Namespace) -> None:
    method = Method.parse(args.methods[0])
    for name in args.scenarios:
        scenario = load_scenario(name)
        failure_seed, reward_seed, learner_seed = first_block_seeds(args.seed)
        failures = scenario.draw_runs(args.runs, np.random.default_rng(failure_seed))
        learner = make_batch_learner(method, args.runs, learner_seed, scenario)
        model = scenario.reward_model(RewardModel.from_file(None))
        performance, reasons, states_at = play_with_reasons(
            learner, failures, model, np.random.default_rng(reward_seed)
        )
        truth = scenario.decisive_state[failures.situation]
        batches = getattr(learner, "batches_", [learner])
        best = learner.scores_.best() if hasattr(learner, "scores_") else np.zeros(args.runs, int)
        found, true_n, purity = [], [], []
        for r in range(args.runs):
            batch = batches[int(best[r])]
            n = batch.n_
            found_states = batch.state_[r, :n]
            found.append(int(batch.n_states_[r]))
            true_n.append(len(np.unique(truth[r, :n])))
            pure = 0
            for s in np.unique(found_states):
                _, counts = np.unique(truth[r, :n][found_states == s], return_counts=True)
                pure += counts.max()
            purity.append(pure / n)
        late = performance[:, -20:]
        kinds = wrong_kinds(performance, reasons, states_at, truth, late=20)
        print(
            f"{name:12s} final {performance[:, -20:].mean():.3f}  discovered states "
            f"{np.mean(found):.1f} (median {np.median(found):.0f}) for {np.mean(true_n):.1f} "
            f"decisive states met; purity {np.mean(purity):.3f}; late wrong {1 - late.mean():.3f}"
            f" = {kinds}",
            flush=True,
        )


def play_with_reasons(learner, failures, model, rng):
    """:func:`rs_exp.runner.play` (the same draws in the same order), keeping each
    decision's reason and each run's discovered state in its deciding view."""
    performance = np.empty(failures.best.shape, dtype=bool)
    reasons = np.empty(failures.best.shape, dtype=np.int64)
    states_at = np.empty(failures.best.shape, dtype=np.int64)
    runs = np.arange(failures.best.shape[0])
    for t in range(failures.best.shape[1]):
        best, situations = failures.best[:, t], failures.situation[:, t]
        view = learner.scores_.best()
        selection = learner.decide(situations)
        chosen = selection.action
        view_states = np.stack([batch.last_state_ for batch in learner.batches_], axis=1)
        states_at[:, t] = view_states[runs, view]
        success, duration = model.sample(chosen, best, rng)
        learner.learn(None, situations, chosen, model.reward(success, duration))
        performance[:, t] = chosen == best
        reasons[:, t] = selection.reason
    return performance, reasons, states_at


def wrong_kinds(performance, reasons, states_at, truth, late):
    """The late wrong choices by kind, as shares of the late decisions: random (epsilon),
    untried (a solution new to its discovered state), greedy in a mixed state (the
    failure's decisive state is not its state's most common one so far) and greedy in
    its own state."""
    from rs_behavior_recovery.ground_truth.exploration.base import REASONS, Reason

    names = {i: REASONS[i] for i in range(len(REASONS))}
    counts = {"random": 0, "untried": 0, "greedy mixed": 0, "greedy own": 0}
    total = performance[:, -late:].size
    n_attempts = performance.shape[1]
    for r in range(performance.shape[0]):
        for t in range(n_attempts - late, n_attempts):
            if performance[r, t]:
                continue
            reason = names[int(reasons[r, t])]
            if reason is Reason.RANDOM:
                counts["random"] += 1
            elif reason is Reason.UNTRIED:
                counts["untried"] += 1
            else:
                before = truth[r, :t][states_at[r, :t] == states_at[r, t]]
                own = before.size and np.bincount(before).argmax() == truth[r, t]
                counts["greedy own" if own else "greedy mixed"] += 1
    return ", ".join(f"{k} {v / total:.3f}" for k, v in counts.items())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS))
    parser.add_argument("--methods", nargs="+", default=list(METHODS))
    parser.add_argument("--states", action="store_true", help="count the discovered states")
    args = parser.parse_args(argv)
    (states if args.states else curves)(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
