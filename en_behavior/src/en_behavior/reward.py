"""The reward of a recovery attempt (thesis 4.2) and the time spans it is made of.

Time spans (a choice the thesis leaves open, see docs/architecture.md):

* ``t_f``: the failure, i.e. the stamp of the failing behaviour's ``failed`` report.
* ``d_o``: the original failing behaviour's share of the recovery, from ``t_f`` until
  it is done with this attempt: it finished after Continue, it finished after being
  resumed (Halt and resume: the halt, the recovery behaviour and the resumed part all
  count), or it was cancelled (Cancel and replace: the decision's latency).
  With :attr:`TimingOrigin.START`, ``d_o`` instead counts from the moment the original
  started, which includes the time spent before the failure.
* ``d_a``: the alternative behaviour's duration, from its start to its end (Cancel and
  replace only; 0 otherwise).

With the default origin ``d_o + d_a`` is the time from the failure until the goal was
reached, so every technique is rewarded by the inverse of its time to recover.
"""

from __future__ import annotations

import enum

from rs_behavior_recovery.solutions import Technique

MIN_DURATION = 1e-3
"""Seconds: shorter spans count as this long, so that an instant recovery has a finite reward."""


class TimingOrigin(enum.Enum):
    """Where ``d_o`` starts."""

    FAILURE = "failure"
    """At the failure: ``d_o`` is the time the original needs to recover (default)."""
    START = "start"
    """At the original's start: ``d_o`` is the original's whole duration (thesis wording)."""


def recovery_reward(technique: Technique, resolved: bool, d_o: float, d_a: float = 0.0) -> float:
    """Thesis 4.2: ``1/d_o`` for Continue and Halt and resume, ``1/(d_o + d_a)`` for
    Cancel and replace, 0 when the failure was not resolved (or the behaviour gave up)."""
    if d_o < 0 or d_a < 0:
        raise ValueError(f"durations cannot be negative (d_o={d_o}, d_a={d_a})")
    if not resolved or technique is Technique.GIVE_UP:
        return 0.0
    if technique is Technique.CANCEL_AND_REPLACE:
        return 1.0 / max(d_o + d_a, MIN_DURATION)
    return 1.0 / max(d_o, MIN_DURATION)
