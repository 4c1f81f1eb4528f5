"""The live robot's non-symbolic recoverer (thesis chapter 5, and the rules beyond it).

``FailureContext.observation`` is the failure's snapshot: a ``(colour, depth)`` pair, a
mapping with ``colour`` and ``depth``, or a ready feature vector of the feature set's
size (450 values for 5.1's). ``rule`` picks the learner: the selected neighbours of the
thesis, discovered states (:mod:`.discovery`), several views (:mod:`.views_learner`) or
segment sets in views (:mod:`.objects_learner`).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from rs_behavior_recovery.ground_truth.exploration import Reason, make_exploration
from rs_behavior_recovery.non_symbolic.config import (
    NonSymbolicConfig,
    ValueRule,
    load_non_symbolic_config,
)
from rs_behavior_recovery.non_symbolic.discovery import DiscoveryLearner
from rs_behavior_recovery.non_symbolic.features import as_feature_vector
from rs_behavior_recovery.non_symbolic.learner import Choice, NonSymbolicLearner
from rs_behavior_recovery.non_symbolic.objects_learner import ObjectsLearner
from rs_behavior_recovery.non_symbolic.remembered import (
    features_from_words,
    features_word,
    is_stored_text,
)
from rs_behavior_recovery.non_symbolic.views_learner import ViewsLearner, ViewsLook, explain
from rs_behavior_recovery.recoverer import (
    Decision,
    FailureContext,
    Recoverer,
    SolutionNames,
    choice_generator,
)
from rs_behavior_recovery.solutions import SOLUTIONS


class NonSymbolicRecoverer(Recoverer):
    """Chooses from the rewards of the most similar failures it remembers (5.2-5.4).

    Option names map onto :data:`SOLUTIONS`; a name outside them gets a new action. The
    features of the last chosen-for context are kept, so :meth:`learn` on the same
    context does not describe the snapshot twice.
    """

    def __init__(self, config: NonSymbolicConfig | None = None, random_state: Any = None) -> None:
        self.config = config if config is not None else NonSymbolicConfig()
        self.random_state = random_state
        self.actions_ = SolutionNames(
            [solution.value for solution in SOLUTIONS], grow=lambda: self._add_action()
        )
        self.discovery_: DiscoveryLearner | None = None
        self.views_: ViewsLearner | None = None
        if self.config.rule is ValueRule.VIEWS:
            self.views_ = ViewsLearner(
                self.config.view_list(),
                self.config.features.hue_depth.depth_bins,
                make_exploration(self.config.exploration),
                self.config.radius,
                n_features=self.config.features.n_features,
                n_actions=len(self.actions_),
                random_state=random_state,
                blocks=self.config.features.hue_depth_blocks,
                kin=self.config.kin_config(),
            )
        if self.config.rule is ValueRule.OBJECTS:
            self.views_ = ObjectsLearner(
                self.config.object_view_list(),
                self.config.features.objects,
                self.config.set_weights,
                make_exploration(self.config.exploration),
                self.config.state_rule,
                self.config.radius,
                self.config.bandwidth,
                self.config.concentration,
                n_actions=len(self.actions_),
                random_state=random_state,
                kin=self.config.kin_config(),
            )
        if self.config.rule is ValueRule.DISCOVERED_STATES:
            self.discovery_ = DiscoveryLearner(
                make_exploration(self.config.exploration),
                self.config.radius,
                n_features=self.config.features.n_features,
                n_actions=len(self.actions_),
                random_state=random_state,
                pool_k=self.config.pool_k,
            )
        self.learner_ = NonSymbolicLearner(
            self.config.selector(),
            make_exploration(self.config.exploration),
            n_features=self.config.features.n_features,
            n_actions=len(self.actions_),
            prefix=self.config.prefix,
            random_state=random_state,
        )
        self.last_choice_: Choice | None = None
        self._last: tuple[FailureContext, np.ndarray] | None = None
        self._state: tuple[FailureContext, int] | None = None
        self._look: tuple[FailureContext, ViewsLook] | None = None

    # -- Recoverer -------------------------------------------------------------------------
    def choose(self, context: FailureContext) -> Decision:
        features = self._features(context)
        if self.views_ is not None:
            return self._choose_by_views(context, features, self.views_)
        if self.discovery_ is not None:
            return self._choose_by_state(context, features, self.discovery_)
        # Each choice draws from (seed, attempt), so a brain restarted from its stored
        # experience chooses as the uninterrupted one.
        self.learner_.rng_ = choice_generator(self.random_state, int(self.learner_.attempts_[0]))
        choice = self.learner_.choose(features, self.actions_.available(context.options))
        self.last_choice_ = choice
        action = int(choice.selection.action[0])
        k, n = int(choice.cutoffs.k[0]), self.learner_.memory_.n_
        return Decision(
            solution=self.actions_[action],
            state=f"nearest {k} of {n}",
            explanation=self._explain(choice, action, k),
        )

    def learn(self, context: FailureContext, decision: Decision, reward: float) -> None:
        action = self.actions_.index(decision.solution)
        features = self._features(context)
        if self.views_ is not None:
            self.views_.learn(self._look_of(context, features, self.views_), action, float(reward))
            return
        if self.discovery_ is not None:
            state = self._state_of(context, features, self.discovery_)
            self.discovery_.learn(features, state, action, float(reward))
            return
        self.learner_.learn(features, action, float(reward))

    def statistics(self) -> list[tuple[str, str, int, float, float]]:
        """Per solution over all experience: ``("all", solution, count, mean, std)``."""
        memory = self.learner_.memory_
        if self.views_ is not None:
            memory = self.views_.memory_
        elif self.discovery_ is not None:
            memory = self.discovery_.memory_
        rows = []
        for a, name in enumerate(self.actions_):
            rewards = memory.rewards[memory.actions == a]
            if rewards.size:
                std = float(rewards.std(ddof=1)) if rewards.size > 1 else 0.0
                rows.append(("all", name, int(rewards.size), float(rewards.mean()), std))
        return rows

    # -- internals -------------------------------------------------------------------------
    def _add_action(self) -> None:
        self.learner_.add_action()
        if self.discovery_ is not None:
            self.discovery_.add_action()
        if self.views_ is not None:
            self.views_.add_action()

    def _look_of(
        self, context: FailureContext, features: np.ndarray, learner: ViewsLearner
    ) -> ViewsLook:
        """Where the context's snapshot falls in the views (as chosen for, if it was)."""
        if self._look is not None and self._look[0] is context:
            return self._look[1]
        return learner.look(features)

    def _choose_by_views(
        self, context: FailureContext, features: np.ndarray, learner: ViewsLearner
    ) -> Decision:
        available = self.actions_.available(context.options)  # new names first: new actions
        look = learner.look(features)
        self._look = (context, look)
        rng = choice_generator(self.random_state, learner.attempts)
        arms = learner.arms(look)
        selection = learner.choose(arms, available, rng, look)
        action = int(selection.action[0])
        name = self.actions_[action].replace("_", " ")
        view = learner.views[look.view].value
        return Decision(
            solution=self.actions_[action],
            state=f"{view} state {int(look.states[look.view])}",
            explanation=explain(name, learner, look, selection, arms, action),
        )

    def _state_of(
        self, context: FailureContext, features: np.ndarray, learner: DiscoveryLearner
    ) -> int:
        """The discovered state of the context's snapshot (the one chosen for, if any)."""
        if self._state is not None and self._state[0] is context:
            return self._state[1]
        return learner.state_of(features)[0]

    def _choose_by_state(
        self, context: FailureContext, features: np.ndarray, learner: DiscoveryLearner
    ) -> Decision:
        available = self.actions_.available(context.options)  # new names first: new actions
        state, new, distance = learner.state_of(features)
        self._state = (context, state)
        rng = choice_generator(self.random_state, learner.attempts)
        arms = learner.arms(features, state)
        selection = learner.choose(arms, available, rng)
        action = int(selection.action[0])
        name = self.actions_[action].replace("_", " ")
        reason = selection.reason_of(0)
        where = (
            f"a new kind of failure (nothing I remember within {learner.radius:g})"
            if new
            else f"failure kind {state} (nearest remembered snapshot {distance:.3f} away)"
        )
        if reason is Reason.RANDOM:
            why = "to explore: a random choice"
        elif int(arms.count[0, action]) < 2:
            why = "because I have hardly tried it there"
        else:
            why = (
                f"because its reward there is the most promising (mean "
                f"{float(arms.mean[0, action]):.2f} over {int(arms.count[0, action])} tries)"
            )
        return Decision(
            solution=self.actions_[action],
            state=f"kind {state}",
            explanation=f"I will {name}, {why}: this looks like {where}.",
        )

    def remembered(self, context: FailureContext) -> str:
        """The snapshot's features as one word, read back when a store is replayed."""
        return features_word(self._features(context), self.config.features)

    def _features(self, context: FailureContext) -> np.ndarray:
        if self._last is not None and self._last[0] is context:
            return self._last[1]
        observation = context.observation
        if is_stored_text(observation):  # a replayed experience's words
            features = features_from_words(observation, self.config.features)
        else:
            features = as_feature_vector(observation, self.config.features)
        self._last = (context, features)
        return features

    def _explain(self, choice: Choice, action: int, k: int) -> str:
        name = self.actions_[action].replace("_", " ")
        reason = choice.selection.reason_of(0)
        if reason is Reason.RANDOM:
            return f"I will {name} to explore: a random choice."
        if k == 0:
            return f"I will {name}: I remember no failure like this one yet."
        if reason is Reason.UNTRIED:
            return (
                f"I will {name}, because I have not tried it in the {k} most similar "
                "failures I remember."
            )
        n = int(choice.arms.count[0, action])
        mean = float(choice.arms.mean[0, action])
        return (
            f"I will {name}, because in the {k} most similar failures I remember it "
            f"earned the best reward (mean {mean:.2f} over {n} tries)."
        )


def create_non_symbolic(
    config: Mapping | None = None, random_state: Any = None
) -> NonSymbolicRecoverer:
    """A :class:`NonSymbolicRecoverer` from a (nested or dotted) config mapping."""
    return NonSymbolicRecoverer(load_non_symbolic_config(config), random_state)
