"""Feature weights from the overlap of class densities (thesis 7.5.1, eq. 7.1).

    w(f, c) = 1 - integral over [min f, max f] of p(f, c, x) * mean_{o != c} p(f, o, x) dx

with p a Gaussian kernel density estimate (scikit-learn's KernelDensity, 7.5.1). Each
feature is first scaled to [0, 1] by its range over all training vectors, so that one
bandwidth (in units of that range: `templates.bandwidth`, default 0.2) suits every
feature, and the densities are renormalised to integrate to 1 on [0, 1]. The integral
of a product of two densities is not bounded by 1 (two equal narrow densities give about
1 / (2 sqrt(pi) bandwidth)), so it is divided by its Cauchy-Schwarz bound
sqrt(int p^2 int q^2): the overlap is 1 for equal densities and 0 for disjoint ones, and
the weight stays in [0, 1]. A feature that is constant over the training set carries no
information and weighs 0.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from sklearn.neighbors import KernelDensity

GRID_POINTS = 256
"""Integration points on [0, 1] (trapezoidal rule)."""


def overlap_weights(
    features: np.ndarray,
    labels: np.ndarray | Sequence[str],
    classes: Sequence[str],
    bandwidth: float,
) -> np.ndarray:
    """(n_classes, n_features) weights of eq. 7.1 for the rows of `features` labelled
    `labels`; a class with no rows gets weight 1 (nothing overlaps it)."""
    features = np.asarray(features, dtype=float)
    labels = np.asarray(labels)
    low, high = features.min(axis=0), features.max(axis=0)
    span = np.where(high > low, high - low, 1.0)
    scaled = (features - low) / span
    grid = np.linspace(0.0, 1.0, GRID_POINTS)
    weights = np.ones((len(classes), features.shape[1]))
    for f in range(features.shape[1]):
        if high[f] <= low[f]:
            weights[:, f] = 0.0
            continue
        densities = [_density(scaled[labels == c, f], grid, bandwidth) for c in classes]
        for i, p in enumerate(densities):
            others = [q for j, q in enumerate(densities) if j != i and q is not None]
            if p is None or not others:
                continue
            q = np.mean(others, axis=0)  # sum over o != c divided by N - 1
            bound = np.sqrt(np.trapz(p * p, grid) * np.trapz(q * q, grid))
            overlap = np.trapz(p * q, grid) / bound if bound > 0 else 0.0
            weights[i, f] = float(np.clip(1.0 - overlap, 0.0, 1.0))
    return weights


def _density(values: np.ndarray, grid: np.ndarray, bandwidth: float) -> np.ndarray | None:
    if values.size == 0:
        return None
    kde = KernelDensity(kernel="gaussian", bandwidth=bandwidth).fit(values[:, None])
    p = np.exp(kde.score_samples(grid[:, None]))
    mass = np.trapz(p, grid)
    return p / mass if mass > 0 else p
