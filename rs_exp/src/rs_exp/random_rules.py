"""Scenario files of random rules: a benchmark nobody wrote a representation for.

A seeded generator writes scenario files whose ``best`` is a list of 1-3 ``when``
branches, each a conjunction over one variable of 1-3 predicates of distinct facets (a
type or its generalisation, a colour or a group of two, a location or ``Side``, a
distance), every branch with its own solution, and an ``otherwise`` with another. Each
file draws from all situations or only the blocking ones, by situation or by state, and
some introduce their states one at a time. Its ``decisive: rule`` makes the oracle the
branch oracle: it is told which branch holds. A branch that never decides (it holds in
no situation the earlier ones leave) is drawn again, as is an ``otherwise`` of nothing.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from rs_exp.scenario import ScenarioError, load_scenario
from rs_util.atomic_files import atomic_output
from rs_util.cli import ArgumentParser, entry_point, positive_int

TYPES = ("Box", "Ball", "Person", "Object")
COLOURS = ("Red", "Green", "Blue", "Yellow")
LOCATIONS = ("Middle", "Left", "Right", "Side")
DISTANCES = ("Nearby", "Distant")
SOLUTIONS = ("continue", "push", "ask", "alternative_route")
ATTEMPTS = 200
INTRODUCE_EVERY = 40


def predicate(facet: str, rng: np.random.Generator) -> str:
    """One predicate of ``facet`` over ``x``; a colour is a group of two a third of times."""
    if facet == "colour" and rng.random() < 1 / 3:
        first, second = rng.choice(len(COLOURS), size=2, replace=False)
        return f"({COLOURS[first]}(x) ∨ {COLOURS[second]}(x))"
    words = {"type": TYPES, "colour": COLOURS, "location": LOCATIONS, "distance": DISTANCES}
    word = words[facet][rng.integers(len(words[facet]))]
    return f"{word}(x)"


def branch(rng: np.random.Generator, blocking_only: bool) -> str:
    """∃x(P1(x) ∧ ...): 1-3 predicates of distinct facets (type or colour where nothing
    stands but at the blocking position)."""
    facets = ["type", "colour"] if blocking_only else ["type", "colour", "location", "distance"]
    size = int(rng.integers(1, min(3, len(facets)) + 1))
    chosen = sorted(rng.choice(len(facets), size=size, replace=False))
    return f"∃x({' ∧ '.join(predicate(facets[i], rng) for i in chosen)})"


def scenario_text(index: int, rng: np.random.Generator) -> str:
    """One scenario file's YAML text (not yet checked)."""
    blocking_only = bool(rng.random() < 0.5)
    incremental = bool(rng.random() < 0.25)
    draw = "state" if rng.random() < 0.5 else "situation"
    n_branches = int(rng.integers(1, 4))
    solutions = [SOLUTIONS[i] for i in rng.permutation(len(SOLUTIONS))]
    lines = [
        f"name: random_rule_{index:02d}",
        "description: A random rule of the benchmark (rs_exp.random_rules).",
        f"situations: {'blocking' if blocking_only else 'all'}",
        f"state: {'blocking_type' if incremental else 'full_scene'}",
        "decisive: rule",
        "best:",
    ]
    for i in range(n_branches):
        lines += [f"  - when: {branch(rng, blocking_only)}", f"    solution: {solutions[i]}"]
    lines += [f"  - otherwise: {solutions[n_branches]}", f"attempts: {ATTEMPTS}", f"draw: {draw}"]
    if incremental:
        lines.append(f"introduce_every: {INTRODUCE_EVERY}")
    return "\n".join(lines) + "\n"


def write_rule_files(out: Path, n_files: int, seed: int) -> list[Path]:
    """``n_files`` scenario files in ``out``, every branch and the ``otherwise`` deciding
    some situation of the file."""
    rng = np.random.default_rng(seed)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for index in range(n_files):
        path = out / f"random_rule_{index:02d}.yaml"
        while True:
            with atomic_output(path) as stream:
                stream.write(scenario_text(index, rng))
            scenario = load_scenario(path)
            if len(scenario.decisive_labels) == len(scenario.best.when) + 1:
                break
        paths.append(path)
    return paths


@entry_point("random_rules", ScenarioError)
def main(argv: list[str]) -> int:
    parser = ArgumentParser(prog="random_rules", description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="folder of the scenario files")
    parser.add_argument("--files", type=positive_int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    for path in write_rule_files(Path(args.out), args.files, args.seed):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
