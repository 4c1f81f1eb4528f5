"""The exploration schemes of thesis 4.3 as method presets (``naive25``, ``egreedy``, ``ie``).

Every recoverer with an ``exploration`` section in its config takes them: the ground-truth
recoverer (``ground_truth/naive25``) and the non-symbolic one (``non_symbolic/ie``).
"""

from __future__ import annotations

from rs_behavior_recovery.ground_truth.exploration.base import ExplorationScheme
from rs_behavior_recovery.plugins import Presets


def exploration_presets(section: str = "exploration") -> Presets:
    """Each scheme by its name, and ``naive<N>``: Naive with N random training attempts;
    overrides may name the keys of the ``section`` alone (``egreedy,epsilon=0.1``)."""

    def naive(n: int) -> dict[str, object]:
        return {f"{section}.scheme": ExplorationScheme.NAIVE.value, f"{section}.n": n}

    return Presets(
        named={scheme.value: {f"{section}.scheme": scheme.value} for scheme in ExplorationScheme},
        numbered={ExplorationScheme.NAIVE.value: naive},
        bare=(section,),
        default=ExplorationScheme.EGREEDY.value,
    )
