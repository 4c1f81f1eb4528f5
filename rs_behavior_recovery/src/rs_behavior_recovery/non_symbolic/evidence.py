"""Failure states discovered on evidence: a Chinese-restaurant-process assignment.

:mod:`.discovery` puts a failure in the state of its nearest stored snapshot within a
fixed radius. That chains (one near snapshot of an old state is enough to join it, so a
new object's first snapshots run into an old state) and fragments (a state's snapshots
farther apart than the radius open new states, each learned alone). Here every stored
snapshot of a state is evidence for it, weighed by how near it is:

1. each of the ``neighbours`` nearest stored snapshots ``j``, at distance ``d_j``, votes
   ``exp(-d_j^2 / (2 h^2))`` (``h`` the ``bandwidth``): a Gaussian kernel, the
   likelihood of the failure under a component centred on it;
2. a state's evidence is the sum of its snapshots' votes: the Chinese restaurant
   process's prior ``n_s`` times the kernel-density likelihood ``mean_j K(d_j)``, over
   the failure's neighbourhood (so a large state cannot pile up the faint votes of its
   far members and swallow its neighbours);
3. a new state's evidence is the ``concentration`` alpha (its prior times the base
   density, one number);
4. the failure joins the state of the most evidence (the maximum a posteriori seat;
   ties: the older state), a new one when none has more than alpha.

A state grows on evidence: the more of its snapshots lie near, the farther a failure
may be and still join it, so a dense state is learned once instead of in fragments; and
where the nearest snapshot is of one state but most of the neighbourhood of another, the
neighbourhood decides, so a lone snapshot chained into the wrong state does not pull the
next failures after it.
"""

from __future__ import annotations

import enum

import numpy as np


class StateRule(enum.Enum):
    """How a failure is placed among the discovered states."""

    EVIDENCE = "evidence"
    """The state of most kernel evidence, or a new one below the concentration
    (:mod:`.evidence`)."""
    RADIUS = "radius"
    """The nearest snapshot's state within the radius (:mod:`.discovery`)."""


def evidence_states(
    distance: np.ndarray,
    states: np.ndarray,
    n_states: np.ndarray,
    bandwidth: float,
    concentration: float,
    neighbours: int = 10,
) -> tuple[np.ndarray, np.ndarray]:
    """The state of each run's failure, and whether it is new: arrays (R,).

    ``distance`` (R, N) from the failure to every stored snapshot, ``states`` (R, N) their
    states, ``n_states`` (R,) the states each run has discovered (steps 1-4).
    """
    n_runs, n = distance.shape
    n_states = np.asarray(n_states)
    if n == 0:
        return n_states.copy(), np.ones(n_runs, dtype=bool)
    width = int(n_states.max(initial=0)) + 1
    if n > neighbours:  # only the nearest vote: a large state cannot pile up far evidence
        nearest = np.argpartition(distance, neighbours - 1, axis=1)[:, :neighbours]
        distance = np.take_along_axis(distance, nearest, axis=1)
        states = np.take_along_axis(states, nearest, axis=1)
    votes = np.exp(-0.5 * (distance / bandwidth) ** 2)  # 1.
    keys = (np.arange(n_runs)[:, None] * width + states).ravel()
    evidence = np.bincount(keys, weights=votes.ravel(), minlength=n_runs * width)  # 2.
    evidence = evidence.reshape(n_runs, width)
    best = np.argmax(evidence, axis=1)  # 4. (ties: the first, the older state)
    new = evidence[np.arange(n_runs), best] <= concentration  # 3.
    return np.where(new, n_states, best), new
