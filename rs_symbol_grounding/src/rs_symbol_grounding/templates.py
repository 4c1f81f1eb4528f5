"""Concept templates: creation (thesis 7.5) and classification (7.6, 7.6.1).

```python
templates = ConceptTemplates(random_state=0).fit(observations, concepts, properties)
detections = templates.classify(features)      # one frame's (n_surfaces, 28) matrix
templates.save("templates.npz"); ConceptTemplates.load("templates.npz")
```
An observation is the feature matrix of one training frame, all of whose surfaces show
its one concept (7.1: a single concept in the empty place).
"""

from __future__ import annotations

import dataclasses
import os
import time
from collections.abc import Mapping, Sequence
from typing import Literal, overload

import numpy as np
from sklearn.cluster import KMeans

from rs_util import concepts

from .neighbours import NeighbourVote
from .perception import FEATURE_NAMES
from .weights import overlap_weights

PROPERTIES: tuple[str, ...] = tuple(facet.value for facet in concepts.PROPERTIES)
"""The properties of every concept (`rs_util.concepts.PROPERTIES`), classified in 7.6.1."""
GROUND_PLANE = [FEATURE_NAMES.index("centroid_x"), FEATURE_NAMES.index("centroid_y")]
"""Centroid coordinates on the floor of the reference frame (x forward, y left): the parts
of one concept (a person's legs, torso and head) lie above each other, so instances are
told apart by these two alone."""


@dataclasses.dataclass(frozen=True)
class Detection:
    """One concept found in a frame: what it is perceived as and the surfaces that show it."""

    concept: concepts.Concept
    """Its type (the template that matched) and its properties (7.6.1's votes)."""
    surfaces: tuple[int, ...]


class ConceptTemplates:
    """Prototype templates of concepts and kNN classifiers of their properties."""

    # What fit (or load) learns.
    classes_: tuple[str, ...]
    mean_: np.ndarray
    scale_: np.ndarray
    weights_: np.ndarray
    """(n_classes, 28) feature weights of eq. 7.1."""
    prototypes_: list[np.ndarray]
    prototype_sigma_: list[np.ndarray]
    count_mean_: np.ndarray
    count_std_: np.ndarray
    property_names_: tuple[str, ...]
    property_data_: dict[tuple[str, str], tuple[np.ndarray, np.ndarray, np.ndarray]]
    """Per (concept, property): the feature weights, the weighted training rows, their values."""

    def __init__(
        self,
        bandwidth: float = 0.2,
        match_sigma: float = 2.5,
        presence_sigma: float = 2.0,
        n_neighbors: int = 3,
        instance_radius: float = 0.6,
        max_instances: int = 1,
        vote_radius: float = 0.2,
        random_state: int | None = 0,
    ) -> None:
        self.bandwidth = bandwidth
        self.match_sigma = match_sigma
        self.presence_sigma = presence_sigma
        self.n_neighbors = n_neighbors
        self.instance_radius = instance_radius
        self.max_instances = max_instances
        self.vote_radius = vote_radius
        self.random_state = random_state

    # -- 7.5: template creation ------------------------------------------------------------
    def fit(
        self,
        observations: Sequence[np.ndarray],
        concepts: Sequence[str],
        properties: Sequence[Mapping[str, str]] | None = None,
    ) -> ConceptTemplates:
        """Learn from training observations; observations without surfaces are skipped."""
        observations, concepts, properties = _validated(observations, concepts, properties)
        x = np.concatenate(observations)
        y = np.concatenate([[c] * len(o) for o, c in zip(observations, concepts, strict=True)])
        self.classes_ = tuple(sorted(set(concepts)))
        # 7.5.2: standardise, then weight by eq. 7.1 per class (7.5.1).
        self.mean_ = x.mean(axis=0)
        self.scale_ = np.where(x.std(axis=0) > 0, x.std(axis=0), 1.0)
        z = (x - self.mean_) / self.scale_
        self.weights_ = overlap_weights(z, y, self.classes_, self.bandwidth)
        # 7.5.3: k-means prototypes, k from the mean number of vectors per observation.
        self.prototypes_, self.prototype_sigma_ = [], []
        for i, c in enumerate(self.classes_):
            counts = [len(o) for o, k in zip(observations, concepts, strict=True) if k == c]
            zc = z[y == c] * self.weights_[i]
            k = int(min(len(zc), max(1, round(float(np.mean(counts))))))
            kmeans = KMeans(
                n_clusters=k, max_iter=300, tol=1e-4, n_init=10, random_state=self.random_state
            ).fit(zc)
            distances = np.linalg.norm(zc - kmeans.cluster_centers_[kmeans.labels_], axis=1)
            self.prototypes_.append(kmeans.cluster_centers_)
            self.prototype_sigma_.append(_sigmas(distances, kmeans.labels_, k))
        # 7.6: the number of matching vectors a present concept shows, from training itself.
        self.count_mean_, self.count_std_ = (
            np.zeros(len(self.classes_)),
            np.zeros(len(self.classes_)),
        )
        for i, c in enumerate(self.classes_):
            matches = [
                int(np.sum(self._match(o) == i))
                for o, k in zip(observations, concepts, strict=True)
                if k == c
            ]
            self.count_mean_[i], self.count_std_[i] = np.mean(matches), np.std(matches)
        # 7.6.1: the property kNN of each concept, on its own training surfaces only.
        self.property_names_ = tuple(sorted({k for p in properties for k in p}))
        self.property_data_ = {}
        for c in self.classes_:
            rows = y == c
            for name in self.property_names_:
                values = np.concatenate(
                    [
                        [p[name]] * len(o)
                        for o, p, k in zip(observations, properties, concepts, strict=True)
                        if k == c
                    ]
                )
                weights = overlap_weights(
                    z[rows], values, sorted(set(values)), self.bandwidth
                ).mean(axis=0)
                self.property_data_[(c, name)] = (weights, z[rows] * weights, values)
        self._build_neighbours()
        return self

    # -- 7.6: classification ---------------------------------------------------------------
    def classify(
        self, features: np.ndarray, times: dict[str, float] | None = None
    ) -> list[Detection]:
        """The concepts present in one frame, each with its properties (7.6, 7.6.1); with
        `times`, the milliseconds of ``template_matching`` and ``property_knn`` go in it."""
        start = time.perf_counter()
        self._check_fitted()
        features = np.asarray(features, dtype=float).reshape(-1, len(FEATURE_NAMES))
        match, score = self._match(features, scores=True)
        z = (features - self.mean_) / self.scale_
        ground = features[:, GROUND_PLANE]
        match = _local_majority(match, ground, self.vote_radius)
        candidates = []
        for i, c in enumerate(self.classes_):
            needed = max(1.0, self.count_mean_[i] - self.presence_sigma * self.count_std_[i])
            candidates += [
                (c, g)
                for g in _instances(ground, np.flatnonzero(match == i), self.instance_radius)
                if len(g) >= needed - 1e-9
            ]
        # Instances with more matching surfaces first (of as many, the closer match), at
        # most max_instances of a type.
        candidates.sort(key=lambda cg: (-len(cg[1]), float(np.mean(score[cg[1]]))))
        kept: list[tuple[str, np.ndarray]] = []
        for c, group in candidates:
            if not self.max_instances or sum(k == c for k, _ in kept) < self.max_instances:
                kept.append((c, group))
        matched = time.perf_counter()
        detections = []
        for c, group in kept:
            props = {name: self._vote(c, name, z[group]) for name in self.property_names_}
            concept = concepts.Concept.from_text({"type": c, **props})
            detections.append(Detection(concept, tuple(int(g) for g in group)))
        if times is not None:
            times["template_matching"] = 1000.0 * (matched - start)
            times["property_knn"] = 1000.0 * (time.perf_counter() - matched)
        return sorted(detections, key=lambda d: (d.concept.type, d.surfaces))

    def surface_classes(self, features: np.ndarray) -> list[str | None]:
        """The concept each surface matches, None for background (figure 7.4 (c))."""
        self._check_fitted()
        match = self._match(np.asarray(features, dtype=float).reshape(-1, len(FEATURE_NAMES)))
        return [self.classes_[m] if m >= 0 else None for m in match]

    @overload
    def _match(self, features: np.ndarray) -> np.ndarray: ...

    @overload
    def _match(
        self, features: np.ndarray, scores: Literal[True]
    ) -> tuple[np.ndarray, np.ndarray]: ...

    def _match(
        self, features: np.ndarray, scores: bool = False
    ) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
        """Per surface the class of the closest prototype in standard deviations, or -1
        when even that is farther than match_sigma (background, 7.3 and 7.6); with
        `scores`, also that distance."""
        if len(features) == 0:
            empty = np.zeros(0, dtype=int)
            return (empty, np.zeros(0)) if scores else empty
        z = (features - self.mean_) / self.scale_
        distances = np.full((len(z), len(self.classes_)), np.inf)
        for i in range(len(self.classes_)):
            zc = z * self.weights_[i]
            d = np.linalg.norm(zc[:, None, :] - self.prototypes_[i][None], axis=2)
            distances[:, i] = (d / self.prototype_sigma_[i][None]).min(axis=1)
        best = distances.argmin(axis=1)
        closest = distances[np.arange(len(z)), best]
        match = np.where(closest <= self.match_sigma, best, -1)
        return (match, closest) if scores else match

    def _vote(self, concept: str, name: str, z: np.ndarray) -> str:
        weights, _, _ = self.property_data_[(concept, name)]
        return self._neighbours[(concept, name)].predict(z * weights)

    def _build_neighbours(self) -> None:
        self._neighbours = {
            key: NeighbourVote(self.n_neighbors).fit(x, values)
            for key, (_, x, values) in self.property_data_.items()
        }

    def _check_fitted(self) -> None:
        if not hasattr(self, "classes_"):
            raise RuntimeError("ConceptTemplates is not fitted: call fit() or load() first")

    # -- persistence -----------------------------------------------------------------------
    def save(self, path: str | os.PathLike) -> None:
        """An .npz file of the learned state with a versioned JSON header."""
        from .template_io import save_templates

        save_templates(self, path)

    @classmethod
    def load(cls, path: str | os.PathLike) -> ConceptTemplates:
        from .template_io import load_templates

        return load_templates(cls, path)


def _sigmas(distances: np.ndarray, labels: np.ndarray, k: int) -> np.ndarray:
    """Per prototype the standard deviation of its vectors about it: the root mean square
    of their distances (7.5.3). A prototype of one vector borrows the class's mean."""
    sigma = np.array(
        [
            np.sqrt(np.mean(distances[labels == j] ** 2)) if np.any(labels == j) else 0.0
            for j in range(k)
        ]
    )
    fallback = np.sqrt(np.mean(distances**2)) if distances.size else 1.0
    sigma[sigma <= 1e-9] = fallback if fallback > 1e-9 else 1.0
    return sigma


def _local_majority(match: np.ndarray, ground: np.ndarray, radius: float) -> np.ndarray:
    """Each matched surface takes the class most of the matched surfaces within `radius`
    (on the ground plane) have, itself included; a tie keeps its own. Parts of one concept
    stand together: a person's torso that resembles a box among its legs and arms is the
    person's."""
    if radius <= 0 or len(match) == 0:
        return match
    matched = np.flatnonzero(match >= 0)
    out = match.copy()
    for j in matched:
        near = matched[np.linalg.norm(ground[matched] - ground[j], axis=1) <= radius]
        counts = np.bincount(match[near])
        if counts.max() > counts[match[j]]:
            out[j] = int(np.argmax(counts))
    return out


def _instances(centroids: np.ndarray, rows: np.ndarray, radius: float) -> list[np.ndarray]:
    """Single-linkage groups of surfaces whose centroids (across and along the optical
    axis) are within radius of each other."""
    groups: list[list[int]] = []
    for r in rows:
        near = [
            g
            for g in groups
            if np.min(np.linalg.norm(centroids[g] - centroids[r], axis=1)) <= radius
        ]
        merged = [r] + [m for g in near for m in g]
        groups = [g for g in groups if g not in near] + [merged]
    return [np.array(sorted(g)) for g in groups]


def _validated(
    observations: Sequence[np.ndarray],
    concepts: Sequence[str],
    properties: Sequence[Mapping[str, str]] | None,
) -> tuple[list[np.ndarray], list[str], list[dict[str, str]]]:
    if len(observations) != len(concepts):
        raise ValueError(f"{len(observations)} observations but {len(concepts)} concepts")
    if properties is None:
        properties = [{} for _ in concepts]
    if len(properties) != len(concepts):
        raise ValueError(f"{len(properties)} property sets but {len(concepts)} concepts")
    kept = [
        (np.asarray(o, dtype=float).reshape(-1, len(FEATURE_NAMES)), str(c), dict(p))
        for o, c, p in zip(observations, concepts, properties, strict=True)
        if len(o)
    ]
    if not kept:
        raise ValueError("no training observation has a surface")
    if any(not np.all(np.isfinite(o)) for o, _, _ in kept):
        raise ValueError("training features must be finite")
    names = {frozenset(p) for _, _, p in kept}
    if len(names) > 1:
        raise ValueError("every observation must name the same properties")
    return [k[0] for k in kept], [k[1] for k in kept], [k[2] for k in kept]
