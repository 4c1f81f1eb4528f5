"""The Bayesian approach of thesis 6.2, equations 6.2-6.8, over arrays of counts.

Everything is computed from sufficient statistics, so that a decision costs the same
after 10 or 10,000 experiences. For one solution ``s`` (a column of the arrays):

* ``n_success``, ``n_failure`` — experiences of ``s`` with reward > 0 and reward == 0;
* ``o_success``, ``o_failure`` — those of them whose observation contained the symbol ``o``.

A *success* is a score ``ξ(s) > 0`` (6.4, 6.6), a *failure* ``ξ(s) == 0`` (6.5). The
expected values of 6.4-6.6 are taken, as written, over the experiences of ``s``:
``p(o|s) = E(o ∧ ξ(s) > 0)`` is the share of the tries of ``s`` that showed ``o`` *and*
succeeded (docs/symbolic.md compares this with the share of the successes only).

Edge cases (the thesis leaves them open; docs/symbolic.md):

* a solution never tried scores ``p(s|O) = 0.5`` whatever ``O`` (SPEC 7);
* a symbol without evidence for a solution (never seen with it, so that 6.3 reads 0/0)
  is neutral: ``p(s|o) = 0.5``, which cancels in 6.2;
* certain evidence both ways (one symbol at ``p(s|o) = 1``, another at 0, so that 6.2
  reads 0/0) cancels to 0.5;
* an empty set of symbols scores 0.5 (both products of 6.2 are empty, i.e. 1). The
  recoverer never meets it: an empty observation is the symbol ``nothing``.
"""

from __future__ import annotations

import numpy as np

NEUTRAL = 0.5
"""``p(s|o)`` of a symbol without evidence, and ``p(s|O)`` of a solution never tried."""


def prior(n_success: np.ndarray, n_failure: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Equations 6.6 and 6.7: ``p(s) = E(ξ(s) > 0)`` and ``p(u) = 1 - p(s)``.

    ``p(s)`` of a solution never tried is ``NEUTRAL`` (it is not used: see :func:`score`).
    """
    tries = n_success + n_failure
    p_s = np.divide(n_success, tries, out=np.full(np.shape(tries), NEUTRAL), where=tries > 0)
    return p_s, 1.0 - p_s


def likelihoods(
    o_success: np.ndarray, o_failure: np.ndarray, n_success: np.ndarray, n_failure: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Equations 6.4, 6.5 and 6.8: ``p(o|s)``, ``p(o|u)`` and ``p*(o|s)``.

    ``n_success`` and ``n_failure`` broadcast against the per-symbol counts.
    """
    shape = np.broadcast_shapes(np.shape(o_success), np.shape(n_success))
    n_success = np.broadcast_to(n_success, shape)
    n_failure = np.broadcast_to(n_failure, shape)
    tries = n_success + n_failure
    # 6.4: p(o|s) = E(o ∧ ξ(s) > 0), the share of the tries of s that showed o and succeeded.
    p_os = np.divide(o_success, tries, out=np.zeros(shape), where=tries > 0)
    # 6.5: p(o|u) = E(o ∧ ξ(s) = 0), the share of the tries of s that showed o and failed.
    p_ou = np.divide(o_failure, tries, out=np.zeros(shape), where=tries > 0)
    # 6.8: p*(o|s) = [0, p(o|s) - p(o|u), 1]: a symbol seen as often with failure as with
    # success says nothing for s.
    return p_os, p_ou, np.clip(p_os - p_ou, 0.0, 1.0)


def symbol_posterior(
    o_success: np.ndarray, o_failure: np.ndarray, n_success: np.ndarray, n_failure: np.ndarray
) -> np.ndarray:
    """Equation 6.3 with ``p*(o|s)`` of 6.8: ``p(s|o)``, ``NEUTRAL`` without evidence."""
    p_s, p_u = prior(n_success, n_failure)
    _, p_ou, p_star = likelihoods(o_success, o_failure, n_success, n_failure)
    # 6.3: p(s|o) = p*(o|s) p(s) / (p*(o|s) p(s) + p(o|u) p(u)).
    support = p_star * p_s
    total = support + p_ou * p_u
    return np.divide(support, total, out=np.full(total.shape, NEUTRAL), where=total > 0)


def combine(p_so: np.ndarray, present: np.ndarray | None = None, axis: int = -2) -> np.ndarray:
    """Equation 6.2: ``p(s|O) = Π p(s|o) / (Π p(s|o) + Π (1 - p(s|o)))`` over ``o ∈ O``.

    ``present`` masks padding entries along ``axis`` (the symbols); a masked entry is
    neutral. Certain evidence both ways (0/0) gives ``NEUTRAL``.
    """
    if present is not None:
        p_so = np.where(present, p_so, NEUTRAL)
    for_s = np.prod(p_so, axis=axis)
    against = np.prod(1.0 - p_so, axis=axis)
    total = for_s + against
    return np.divide(for_s, total, out=np.full(total.shape, NEUTRAL), where=total > 0)


def score(
    o_success: np.ndarray,
    o_failure: np.ndarray,
    n_success: np.ndarray,
    n_failure: np.ndarray,
    present: np.ndarray | None = None,
) -> np.ndarray:
    """``p(s|O)`` of every solution: 6.2 over 6.3; 0.5 for a solution never tried.

    Shapes: per-symbol counts ``(..., K, A)`` for ``K`` symbols and ``A`` solutions,
    totals ``(..., 1, A)`` (or broadcastable), ``present`` ``(..., K, 1)``; result ``(..., A)``.
    """
    p_so = symbol_posterior(o_success, o_failure, n_success, n_failure)
    p_given_obs = combine(p_so, present, axis=-2)
    tried = np.squeeze(np.asarray(n_success + n_failure) > 0, axis=-2)
    return np.where(tried, p_given_obs, NEUTRAL)
