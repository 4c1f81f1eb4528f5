"""The induced symbolic learner: a decision tree over tests it generates itself (thesis 6.3).

The thesis asks the robot to find for itself which aspects of a failure matter (6.3). The
calibrated learner chooses among representations a person listed; this one lists none:

1. **Candidates.** Every test ∃x(P_type ∧ P_colour ∧ P_location ∧ P_distance) the ontology's
   words allow (:mod:`.induced_tests`), judged once per scene: a ``(S, C)`` truth table.
2. **Evidence.** Per run, scene and solution: successes and failures.
3. **Structure, by marginal likelihood.** Every ``refit_every`` attempts (sparser later),
   each run regrows its tree from the root: a leaf is split by the test whose two sides
   raise the log marginal likelihood of the outcomes most (Beta-Bernoulli per solution,
   prior the solution's overall success rate with weight ``prior_strength``), if the gain
   exceeds ``split_cost`` nats, up to ``max_depth``. Of equal gains the test of fewest
   predicates wins (it is listed first).
4. **Choice, by Thompson sampling.** Each solution's success rate in the scene is drawn
   from its Beta posterior, the scene's own counts over the rate of its leaf (weight
   ``leaf_strength``), and weighed by the solution's mean reward on success; the best draw
   is chosen. Exploration is the posterior's own uncertainty.

Like :class:`~rs_behavior_recovery.symbolic.calibrated.CalibratedBatch` it runs ``R``
independent runs at once (the experiments) or one (the robot), from counts only; a tree
is a pure function of the counts at its refit, so a replay of the same experiences
rebuilds the same trees.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy.special import betaln

from rs_behavior_recovery.ground_truth.exploration.base import greedy
from rs_behavior_recovery.solutions import SOLUTIONS
from rs_behavior_recovery.symbolic.calibrated import smoothed_rate, success_reward
from rs_behavior_recovery.symbolic.induced_tests import CandidateTest
from rs_util.concepts import Concept, scene_key


@dataclasses.dataclass(frozen=True)
class InducedChoice:
    """One solution per run and the evidence it rests on (arrays ``(R,)``)."""

    action: np.ndarray
    leaf: np.ndarray
    """The scene's leaf in the run's tree."""
    successes: np.ndarray
    """Successes of the chosen solution in that leaf."""
    tries: np.ndarray
    exploring: np.ndarray
    """True where another solution has the higher posterior mean."""


@dataclasses.dataclass
class Tree:
    """One run's tree: node ``i`` splits on ``test[i]`` (-1: a leaf, number ``leaf[i]``)."""

    test: list[int] = dataclasses.field(default_factory=lambda: [-1])
    true: list[int] = dataclasses.field(default_factory=lambda: [-1])
    false: list[int] = dataclasses.field(default_factory=lambda: [-1])
    leaf: list[int] = dataclasses.field(default_factory=lambda: [0])

    def route(self, rows: np.ndarray) -> np.ndarray:
        """The leaf of each truth-table row ``(n, C)``."""
        node = np.zeros(len(rows), dtype=np.int64)
        for _ in range(len(self.test)):
            tests = np.asarray(self.test)[node]
            inner = tests >= 0
            if not inner.any():
                break
            holds = rows[np.arange(len(rows)), np.maximum(tests, 0)]
            step = np.where(holds, np.asarray(self.true)[node], np.asarray(self.false)[node])
            node = np.where(inner, step, node)
        return np.asarray(self.leaf)[node]

    def path(self, leaf: int) -> list[tuple[int, bool]]:
        """The tests (and their outcomes) from the root to ``leaf``."""
        node = self.leaf.index(leaf)
        steps: list[tuple[int, bool]] = []
        while node != 0:
            parent = next(i for i in range(len(self.test)) if node in (self.true[i], self.false[i]))
            steps.append((self.test[parent], self.true[parent] == node))
            node = parent
        return steps[::-1]


_HASH_WEIGHTS = np.random.default_rng(20240611).random(1 << 16)
"""Fixed weights that hash a test's column over up to 65536 scenes (no learner draws)."""


class InducedBatch:
    """Per run: a tree over generated tests grown on marginal likelihood, Thompson choice."""

    def __init__(
        self,
        tests: Sequence[CandidateTest],
        n_runs: int = 1,
        n_actions: int = len(SOLUTIONS),
        prior_strength: float = 1.0,
        split_cost: float = 3.0,
        leaf_strength: float = 2.0,
        max_depth: int = 4,
        refit_every: int = 4,
        random_state: Any = None,
        partitions: Sequence[Sequence[int]] = (),
        cell_cost: float = 3.0,
        sample_model: bool = False,
    ) -> None:
        if not tests:
            raise ValueError("need at least one candidate test")
        if not prior_strength > 0.0:
            raise ValueError(f"prior_strength must be positive, got {prior_strength}")
        if not leaf_strength > 0.0:
            raise ValueError(f"leaf_strength must be positive, got {leaf_strength}")
        if max_depth < 0 or refit_every < 1:
            raise ValueError("max_depth must be >= 0 and refit_every >= 1")
        self.tests = list(tests)
        self.n_runs = n_runs
        self.n_actions = n_actions
        self.prior_strength = float(prior_strength)
        self.split_cost = float(split_cost)
        self.leaf_strength = float(leaf_strength)
        self.max_depth = int(max_depth)
        self.refit_every = int(refit_every)
        self.random_state = random_state
        self.rng_ = np.random.default_rng(random_state)
        self.scenes_: dict[tuple[str, ...], int] = {}
        self.holds_ = np.zeros((16, len(self.tests)), dtype=bool)
        self._by_concept: dict[Concept, np.ndarray] = {}
        self.success_ = np.zeros((n_runs, 16, n_actions), dtype=np.int32)
        self.failure_ = np.zeros((n_runs, 16, n_actions), dtype=np.int32)
        self.leaf_of_ = np.zeros((n_runs, 16), dtype=np.int64)
        n_leaves = 2**self.max_depth
        self.leaf_success_ = np.zeros((n_runs, n_leaves, n_actions), dtype=np.int64)
        self.leaf_failure_ = np.zeros((n_runs, n_leaves, n_actions), dtype=np.int64)
        self.n_success_ = np.zeros((n_runs, n_actions), dtype=np.int64)
        self.n_failure_ = np.zeros((n_runs, n_actions), dtype=np.int64)
        self.reward_sum_ = np.zeros((n_runs, n_actions))
        self.trees_ = [Tree() for _ in range(n_runs)]
        self.learned_ = 0
        self.next_refit_ = self.refit_every
        self._tables: tuple[np.ndarray, ...] = ()
        self._runs = np.arange(n_runs)
        # Model averaging (empty ``partitions``: the tree alone, as above). Partition ``p``
        # puts scenes whose tests ``partitions[p]`` hold alike into one cell.
        self.partitions = [np.asarray(tests, dtype=np.int64) for tests in partitions]
        self.cell_cost = float(cell_cost)
        self.sample_model = bool(sample_model)
        n_parts = len(self.partitions)
        self.cells_: list[dict[bytes, int]] = [{} for _ in range(n_parts)]
        self.cell_of_ = np.zeros((n_parts, 16), dtype=np.int64)
        self.cell_success_ = np.zeros((n_runs, n_parts, 4, n_actions), dtype=np.int64)
        self.cell_failure_ = np.zeros((n_runs, n_parts, 4, n_actions), dtype=np.int64)
        self.weights_ = np.zeros((n_runs, 1 + n_parts))
        self.weights_[:, 0] = 1.0
        self._parts = np.arange(n_parts)

    # -- scenes -----------------------------------------------------------------------------
    def add_scene(self, concepts: Sequence[Concept]) -> int:
        """The id of a scene: its row of the truth table, its leaf in every run's tree."""
        key = scene_key(concepts)
        if key in self.scenes_:
            return self.scenes_[key]
        scene = len(self.scenes_)
        if scene == self.holds_.shape[0]:
            self.holds_ = np.pad(self.holds_, ((0, scene), (0, 0)))
            grow = ((0, 0), (0, scene), (0, 0))
            self.success_ = np.pad(self.success_, grow)
            self.failure_ = np.pad(self.failure_, grow)
            self.leaf_of_ = np.pad(self.leaf_of_, ((0, 0), (0, scene)))
            self.cell_of_ = np.pad(self.cell_of_, ((0, 0), (0, scene)))
        row = np.zeros(len(self.tests), dtype=bool)
        for concept in concepts:
            judged = self._by_concept.get(concept)
            if judged is None:
                judged = np.array([t.satisfied_by(concept) for t in self.tests], dtype=bool)
                self._by_concept[concept] = judged
            row |= judged
        self.holds_[scene] = row
        for p, tests in enumerate(self.partitions):
            code = row[tests].tobytes()
            cell = self.cells_[p].setdefault(code, len(self.cells_[p]))
            if cell == self.cell_success_.shape[2]:
                more = ((0, 0), (0, 0), (0, cell), (0, 0))
                self.cell_success_ = np.pad(self.cell_success_, more)
                self.cell_failure_ = np.pad(self.cell_failure_, more)
            self.cell_of_[p, scene] = cell
        for run, tree in enumerate(self.trees_):
            if len(tree.test) > 1:  # a single leaf routes every scene to leaf 0
                self.leaf_of_[run, scene] = tree.route(row[None])[0]
        self.scenes_[key] = scene
        return scene

    # -- the model --------------------------------------------------------------------------
    def prior_mean(self) -> np.ndarray:
        """Each solution's smoothed success rate over all scenes ``(R, A)``."""
        return smoothed_rate(self.n_success_, self.n_failure_)

    def success_reward(self) -> np.ndarray:
        """Each solution's mean reward on success ``(R, A)``, as the calibrated learner's."""
        return success_reward(self.reward_sum_, self.n_success_)

    def choose(self, scenes: np.ndarray, available: np.ndarray | None = None) -> InducedChoice:
        """Per run: a Thompson draw in the scene's leaf (step 4)."""
        scenes = np.asarray(scenes, dtype=np.int64)
        if available is None:
            available = np.ones((self.n_runs, self.n_actions), dtype=bool)
        available = np.broadcast_to(available, (self.n_runs, self.n_actions))
        leaf = self.leaf_of_[self._runs, scenes]
        success = self.leaf_success_[self._runs, leaf]
        failure = self.leaf_failure_[self._runs, leaf]
        m, prior = self.prior_strength, self.prior_mean()
        rate = (success + m * prior) / (success + failure + m)
        if self.partitions:
            rate = self._averaged_rate(rate, scenes)
        # The scene's own counts, the leaf's rate their prior: what the tree does not
        # separate yet, a scene met often enough does.
        m, own = self.leaf_strength, (self._runs, scenes)
        a = self.success_[own] + m * rate
        b = self.failure_[own] + m * (1.0 - rate)
        value = self.success_reward()
        action = greedy(self.rng_.beta(a, b) * value, available, self.rng_)
        mean = a / (a + b) * value
        best_mean = np.where(available, mean, -np.inf).max(axis=1)
        return InducedChoice(
            action=action,
            leaf=leaf,
            successes=success[self._runs, action],
            tries=(success + failure)[self._runs, action],
            exploring=mean[self._runs, action] < best_mean,
        )

    def learn(self, scenes: np.ndarray, actions: np.ndarray, rewards: np.ndarray) -> None:
        """Count each outcome (step 2); regrow the trees when a refit is due (step 3)."""
        scenes = np.asarray(scenes, dtype=np.int64)
        actions = np.asarray(actions, dtype=np.int64)
        rewards = np.asarray(rewards, dtype=float)
        success = rewards > 0.0
        self.success_[self._runs, scenes, actions] += success
        self.failure_[self._runs, scenes, actions] += ~success
        leaf = self.leaf_of_[self._runs, scenes]
        self.leaf_success_[self._runs, leaf, actions] += success
        self.leaf_failure_[self._runs, leaf, actions] += ~success
        self.n_success_[self._runs, actions] += success
        self.n_failure_[self._runs, actions] += ~success
        self.reward_sum_[self._runs, actions] += np.where(success, rewards, 0.0)
        if self.partitions:
            cells = self.cell_of_[:, scenes].T  # (R, P)
            index = (self._runs[:, None], self._parts[None], cells, actions[:, None])
            self.cell_success_[index] += success[:, None]
            self.cell_failure_[index] += ~success[:, None]
        self.learned_ += 1
        if self.learned_ >= self.next_refit_:
            self.refit()
            self.next_refit_ = self.learned_ + self.refit_step(self.learned_)
            if self.partitions:
                self.weights_ = self.model_weights()

    # -- model averaging --------------------------------------------------------------------
    def _averaged_rate(self, tree_rate: np.ndarray, scenes: np.ndarray) -> np.ndarray:
        """The success rate ``(R, A)`` of each run's scene, averaged over the tree and the
        partitions by their posterior weights."""
        m, prior = self.prior_strength, self.prior_mean()
        cells = self.cell_of_[:, scenes].T  # (R, P)
        success = self.cell_success_[self._runs[:, None], self._parts[None], cells]
        failure = self.cell_failure_[self._runs[:, None], self._parts[None], cells]
        rates = (success + m * prior[:, None]) / (success + failure + m)  # (R, P, A)
        w = self.weights_
        if self.sample_model:  # one model per run, drawn by its weight
            drawn = (self.rng_.random(self.n_runs)[:, None] > w.cumsum(axis=1)).sum(axis=1)
            w = np.eye(w.shape[1])[np.minimum(drawn, w.shape[1] - 1)]
        return w[:, :1] * tree_rate + np.einsum("rp,rpa->ra", w[:, 1:], rates)

    def model_weights(self) -> np.ndarray:
        """Posterior weight ``(R, 1 + P)`` of the tree and of each partition: the log
        marginal likelihood of all outcomes less ``split_cost`` per leaf beyond the first
        (the tree) or ``cell_cost`` per cell beyond the first (a partition)."""
        m, prior = self.prior_strength, self.prior_mean()
        alpha, beta = m * prior, m * (1.0 - prior)

        def evidence(s: np.ndarray, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            a, b = alpha[:, None, None], beta[:, None, None]
            ln = betaln(s + a, f + b) - betaln(a, b)
            return ln.sum(axis=(-1, -2)), (s + f).any(axis=-1).sum(axis=-1)

        tree, leaves = evidence(self.leaf_success_[:, None], self.leaf_failure_[:, None])
        parts, cells = evidence(self.cell_success_, self.cell_failure_)
        score = np.concatenate(
            [
                tree - self.split_cost * np.maximum(leaves - 1, 0),
                parts - self.cell_cost * np.maximum(cells - 1, 0),
            ],
            axis=1,
        )
        score -= score.max(axis=1, keepdims=True)
        weight = np.exp(score)
        return weight / weight.sum(axis=1, keepdims=True)

    def refit_step(self, learned: int) -> int:
        """Attempts between refits: ``refit_every`` at first, twice and four times that
        later, and from ``64 * refit_every`` on a sixteenth of the attempts so far (the
        structure settles as evidence grows; a robot with 10,000 experiences regrows its
        tree about every 625)."""
        if learned < 8 * self.refit_every:
            return self.refit_every
        if learned < 16 * self.refit_every:
            return 2 * self.refit_every
        if learned < 64 * self.refit_every:
            return 4 * self.refit_every
        return learned // 16

    def refit(self) -> None:
        """Regrow every run's tree from its counts (step 3)."""
        n_scenes = len(self.scenes_)
        prior = self.prior_mean()
        for run in range(self.n_runs):
            counts = np.concatenate(
                [self.success_[run, :n_scenes], self.failure_[run, :n_scenes]], axis=1
            )
            seen = np.flatnonzero(counts.any(axis=1))
            tree = Tree([], [], [], [])
            self._tables = self._log_tables(prior[run], int(counts.sum()))
            self._grow(tree, seen, counts, 0)
            self.trees_[run] = tree
            self.leaf_of_[run, :n_scenes] = tree.route(self.holds_[:n_scenes])
            leaves = self.leaf_of_[run, seen]
            self.leaf_success_[run] = 0
            self.leaf_failure_[run] = 0
            np.add.at(self.leaf_success_[run], leaves, self.success_[run, seen])
            np.add.at(self.leaf_failure_[run], leaves, self.failure_[run, seen])

    def _grow(self, tree: Tree, scenes: np.ndarray, counts: np.ndarray, depth: int) -> int:
        node = len(tree.test)
        tree.test.append(-1)
        tree.true.append(-1)
        tree.false.append(-1)
        tree.leaf.append(-1)
        split = self._best_split(scenes, counts) if depth < self.max_depth else None
        if split is None:
            tree.leaf[node] = max(tree.leaf) + 1
            return node
        holds = self.holds_[scenes, split]
        tree.test[node] = split
        tree.true[node] = self._grow(tree, scenes[holds], counts, depth + 1)
        tree.false[node] = self._grow(tree, scenes[~holds], counts, depth + 1)
        return node

    def _best_split(self, scenes: np.ndarray, counts: np.ndarray) -> int | None:
        """The test of highest log marginal-likelihood gain above ``split_cost``, or None."""
        if len(scenes) < 2:
            return None
        k = counts[scenes]  # (n, 2A): successes, then failures
        total = k.sum(axis=0)
        # Tests that split these scenes alike are one candidate: keep the first of each
        # (the fewest predicates), found by a hash of its column.
        columns = self.holds_[scenes].astype(np.float64)
        signature = _HASH_WEIGHTS[: len(scenes)] @ columns
        _, first = np.unique(signature, return_index=True)
        first.sort()
        # Exact in float64: counts stay far below 2^53.
        on_true = np.rint(columns[:, first].T @ k).astype(np.int64)
        tries = on_true.sum(axis=1)
        useful = (tries > 0) & (tries < total.sum())
        if not useful.any():
            return None
        first, on_true = first[useful], on_true[useful]
        gain = (
            self._evidence(on_true) + self._evidence(total - on_true) - self._evidence(total[None])
        )
        best = int(np.argmax(gain))  # the first of equal gains: fewest predicates
        return int(first[best]) if gain[best] > self.split_cost else None

    def _log_tables(self, prior: np.ndarray, n: int) -> tuple[np.ndarray, ...]:
        """Cumulative sums of ln(alpha + i), ln(beta + i), ln(alpha + beta + i), i < n, per
        solution: the Beta function's ratios for integer counts."""
        alpha = self.prior_strength * prior
        beta = self.prior_strength * (1.0 - prior)
        steps = np.arange(n + 1)[None, :-1] if n > 0 else np.zeros((1, 0))

        def table(start: np.ndarray) -> np.ndarray:
            logs = np.log(start[:, None] + steps)
            return np.concatenate([np.zeros((len(start), 1)), np.cumsum(logs, axis=1)], axis=1)

        return table(alpha), table(beta), table(alpha + beta)

    def _evidence(self, k: np.ndarray) -> np.ndarray:
        """Log marginal likelihood of the counts ``(..., 2A)`` under a Beta prior per
        solution: ln B(s + alpha, f + beta) - ln B(alpha, beta), summed over solutions."""
        a_n = self.n_actions
        ln_alpha, ln_beta, ln_sum = self._tables
        s, f = k[..., :a_n], k[..., a_n:]
        actions = np.arange(a_n)
        return (ln_alpha[actions, s] + ln_beta[actions, f] - ln_sum[actions, s + f]).sum(axis=-1)

    def add_action(self) -> int:
        """Append a solution for every run (a behaviour declared a new one)."""
        for name in ("success_", "failure_", "leaf_success_", "leaf_failure_"):
            setattr(self, name, np.pad(getattr(self, name), ((0, 0), (0, 0), (0, 1))))
        for name in ("cell_success_", "cell_failure_"):
            grow = ((0, 0), (0, 0), (0, 0), (0, 1))
            setattr(self, name, np.pad(getattr(self, name), grow))
        for name in ("n_success_", "n_failure_", "reward_sum_"):
            setattr(self, name, np.pad(getattr(self, name), ((0, 0), (0, 1))))
        self.n_actions += 1
        return self.n_actions - 1

    def explain(self, run: int, scene: int, action: int) -> tuple[str, int, int]:
        """The rule behind a choice and the chosen solution's successes and tries under it:
        the scene's leaf in the tree, or, where a partition weighs more, the scene's cell
        of it (``a red box is there``)."""
        model = int(np.argmax(self.weights_[run]))
        if model == 0:
            leaf = int(self.leaf_of_[run, scene])
            success = int(self.leaf_success_[run, leaf, action])
            tries = success + int(self.leaf_failure_[run, leaf, action])
            return self.describe_leaf(run, leaf), success, tries
        part, cell = model - 1, int(self.cell_of_[model - 1, scene])
        success = int(self.cell_success_[run, part, cell, action])
        tries = success + int(self.cell_failure_[run, part, cell, action])
        tests = self.partitions[part]
        holds = [self.tests[t].describe() for t in tests[self.holds_[scene, tests]]]
        if holds:
            return " and ".join(holds), success, tries
        fails = [self.tests[t].describe() for t in tests]
        return f"it is not so that {' or that '.join(fails)}", success, tries

    def describe_leaf(self, run: int, leaf: int) -> str:
        """The rule of a leaf: ``a person is there on the left``, with what does not hold."""
        steps = self.trees_[run].path(leaf)
        holds = [self.tests[t].describe() for t, value in steps if value]
        fails = [self.tests[t].describe() for t, value in steps if not value]
        if not steps:
            return "a failure happens (I found no test that decides yet)"
        if not holds:
            return f"it is not so that {' or that '.join(fails)}"
        rule = " and ".join(holds)
        return rule if not fails else f"{rule}, but not that {' or that '.join(fails)}"
