"""What the views tests share: SPEC 2's rewards in a few lines, and snapshots of four
states as hue_depth_doorway vectors (the whole snapshot and what stands in front of the
doorway alike)."""

import numpy as np

from rs_behavior_recovery.solutions import SOLUTIONS, Solution

SAFE = SOLUTIONS.index(Solution.ALTERNATIVE_ROUTE)


def reward_of(action, best, rng):
    """The best succeeds with 0.9, the safe option with 0.5, the others never."""
    p = 0.9 if action == best else 0.5 if action == SAFE else 0.0
    return 1.0 / 10.0 if rng.random() < p else 0.0


def situations(per_state=40, seed=0, jitter=0.01):
    """Four states, each one colour class, its pixels in one of four depth bins at random
    (shares 0.2 plus up to ``jitter``)."""
    rng = np.random.default_rng(seed)
    state = np.repeat(np.arange(4), per_state)
    depth = rng.integers(0, 4, state.size)
    shares = np.zeros((state.size, 10, 4))
    shares[np.arange(state.size), state, depth] = 0.2 + jitter * rng.random(state.size)
    vectors = np.sqrt(shares).reshape(state.size, 40)
    return np.concatenate([vectors, vectors], axis=1), state
