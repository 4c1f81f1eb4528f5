"""What the symbolic recoverer learned of a scenario's rules over the scene, in its words.

Each of a few runs of the scenario trains a :class:`SymbolicRecoverer` (by default
``symbolic/dynamic``, whose representations keep the location and the distance). Then, for
every rule of the scenario's ``best`` list and its ``otherwise``, the simplest situation of
the pool that the rule decides is shown to it once, without learning: what it chooses, the
best solution, and its explanation (thesis 6.3.3), which names the representation and
symbol it went by. The table counts the runs that learned each rule::

    python -m rs_exp.learned_rules --scenario distance --attempts 1000
"""

from __future__ import annotations

import dataclasses
import sys

import numpy as np

from rs_behavior_recovery.recoverer import FailureContext
from rs_behavior_recovery.solutions import SOLUTIONS, Solution
from rs_behavior_recovery.symbolic.recoverer import create_symbolic
from rs_exp.methods import Method
from rs_exp.reward import RewardModel
from rs_exp.scenario import BestRule, Scenario, load_scenario
from rs_exp.situations import Situation
from rs_util.cli import ArgumentParser, entry_point, non_negative_int, positive_int

OPTIONS = tuple(solution.value for solution in SOLUTIONS)
METHOD = "symbolic/dynamic"
"""The recoverer whose rules are shown: its representations keep location and distance."""
ATTEMPTS = 1000
RUNS = 8
"""Independent training runs whose answers are counted."""
"""Attempts of the training run (the rules of a few rare scenes need several hundred)."""


@dataclasses.dataclass(frozen=True)
class Probe:
    """One rule, the situation shown for it, and the recoverer's answer."""

    rule: str
    scene: str
    best: Solution
    chosen: str
    explanation: str

    @property
    def learned(self) -> bool:
        return self.chosen == self.best.value


def probes(scenario: Scenario) -> list[tuple[str, Situation]]:
    """Per rule (then ``otherwise``): the pool's situation with the fewest concepts that
    the rule decides (no earlier rule holds, it does)."""
    if scenario.best.rule is not BestRule.WHEN:
        raise ValueError(f"{scenario.name}: 'best' is no list of rules over the scene")
    rules = [(str(w.formula), w.formula.holds) for w in scenario.best.when]
    rules.append(("otherwise", lambda concepts: True))
    shown = []
    for i, (text, holds) in enumerate(rules):
        earlier = [h for _, h in rules[:i]]
        decided = [
            s
            for s in scenario.pool
            if holds(s.concepts) and not any(h(s.concepts) for h in earlier)
        ]
        if decided:
            shown.append((text, min(decided, key=lambda s: (len(s.concepts), s.label))))
    return shown


def learn_and_ask(
    scenario: Scenario, method: str = METHOD, attempts: int = ATTEMPTS, seed: int = 0
) -> list[Probe]:
    """Train one run of ``attempts`` on ``scenario``, then ask every probe once."""
    recoverer = create_symbolic(Method.parse(method).config(), random_state=seed)
    rng = np.random.default_rng(seed)
    failures = scenario.draw_runs(1, rng, attempts)
    model = scenario.reward_model(RewardModel.from_file())
    situations = {s.index: s for s in scenario.pool}
    for t in range(attempts):
        situation = situations[int(failures.situation[0, t])]
        context = FailureContext("enter_room", OPTIONS, observation=situation.concepts)
        decision = recoverer.choose(context)
        chosen = np.array([SOLUTIONS.index(Solution(decision.solution))])
        success, duration = model.sample(chosen, failures.best[:, t], rng)
        recoverer.learn(context, decision, float(model.reward(success, duration)[0]))
    answers = []
    for rule, situation in probes(scenario):
        context = FailureContext("enter_room", OPTIONS, observation=situation.concepts)
        decision = recoverer.choose(context)
        answers.append(
            Probe(
                rule,
                situation.label,
                scenario.best.of(situation),
                decision.solution,
                decision.explanation,
            )
        )
    return answers


def learn_and_ask_runs(
    scenario: Scenario,
    runs: int = RUNS,
    method: str = METHOD,
    attempts: int = ATTEMPTS,
    seed: int = 0,
) -> list[list[Probe]]:
    """:func:`learn_and_ask` for ``runs`` independent runs (seeds ``seed``, ``seed + 1``, ...);
    one list of probes per rule, one probe per run."""
    per_run = [learn_and_ask(scenario, method, attempts, seed + run) for run in range(runs)]
    return [list(answers) for answers in zip(*per_run, strict=True)]


def markdown(scenario: str, method: str, attempts: int, per_rule: list[list[Probe]]) -> list[str]:
    """A table of the probes, for the report: per rule, in how many runs it was learned and
    the explanation of the first run that learned it (else of the first run)."""
    runs = len(per_rule[0]) if per_rule else 0
    lines = [
        f"What `{method}` learned in `{scenario}` ({runs} runs of {attempts} attempts, each "
        "then asked once per rule, without learning):",
        "",
        "| rule | scene shown | best | learned in | explanation |",
        "|---|---|---|---|---|",
    ]
    for answers in per_rule:
        learned = [a for a in answers if a.learned]
        shown = (learned or answers)[0]
        count = f"{len(learned)} of {runs}" if learned else f"**0 of {runs}**"
        lines.append(
            f"| {shown.rule} | {shown.scene} | {shown.best.value} | {count} | {shown.explanation} |"
        )
    return lines + [""]


@entry_point("learned_rules")
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="learned_rules", description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", nargs="+", default=["location", "distance"])
    parser.add_argument("--method", default=METHOD)
    parser.add_argument("--attempts", type=positive_int, default=ATTEMPTS)
    parser.add_argument("--runs", type=positive_int, default=RUNS)
    parser.add_argument("--seed", type=non_negative_int, default=0)
    args = parser.parse_args(argv)
    for name in args.scenario:
        try:
            scenario = load_scenario(name)
            answers = learn_and_ask_runs(scenario, args.runs, args.method, args.attempts, args.seed)
        except ValueError as error:
            print(f"learned_rules: {error}", file=sys.stderr)
            return 2
        print("\n".join(markdown(name, args.method, args.attempts, answers)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
