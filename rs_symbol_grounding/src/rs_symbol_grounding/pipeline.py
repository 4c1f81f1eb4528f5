"""Symbol perception end to end (figure 7.1): training, `perceive`, and evaluation.

Samples are tuples ``(rgb, depth, intrinsics, ground_truth, camera_pose)``: intrinsics an
`Intrinsics`, a CameraInfo or (fx, fy, cx, cy); ground truth anything `concepts_of` reads
(rs_exp's `GroundTruth`, or a list of concepts); camera_pose the 4 x 4 pose of the optical
frame in the frame the labels are positions in (None, or a 4-tuple without it: the
camera's nominal mounting). So the same functions run on frames rendered by the simulator
and on `rs_exp.dataset.Dataset` samples (`rs_exp.perception.samples.dataset_samples`):

```python
perception = train(dataset_samples("data/dataset", "training"))
result = evaluate(perception, dataset_samples("data/dataset", "failure"))
perception.perceive(rgb, depth, info, camera_pose=T)   # [Concept(type, colour, location,
                                                       #   distance)], rs_util.concepts
```
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Iterable, Iterator, Sequence
from typing import Any, cast

import numpy as np

from rs_util.concepts import Concept, Facet

from .config import PerceptionConfig, load_config
from .perception import (
    FEATURE_NAMES,
    DepthImageError,
    DepthProblem,
    IntrinsicsLike,
    Surface,
    segment,
)
from .templates import PROPERTIES, ConceptTemplates

_PosedSample = tuple[np.ndarray, np.ndarray, IntrinsicsLike, Any, np.ndarray | None]
Sample = _PosedSample | tuple[np.ndarray, np.ndarray, IntrinsicsLike, Any]
"""(rgb H x W x 3 uint8, depth H x W float32 metres, intrinsics, ground truth, camera pose
4 x 4 or None); a 4-tuple has no camera pose."""


class SymbolPerception:
    """Segmentation and features (the PCL core) with learned concept templates."""

    def __init__(self, templates: ConceptTemplates, config: PerceptionConfig | None = None) -> None:
        self.templates = templates
        self.config = config or PerceptionConfig()

    def surfaces(
        self,
        rgb: np.ndarray,
        depth: np.ndarray,
        intrinsics: IntrinsicsLike,
        camera_pose: np.ndarray | None = None,
    ) -> list[Surface]:
        """The frame's surfaces, centroids in the reference frame of `camera_pose` (the
        optical frame's 4 x 4 pose in it; None: the nominal mounting); none for a frame
        without a single depth return."""
        return frame_surfaces(rgb, depth, intrinsics, self.config, camera_pose)

    def perceive(
        self,
        rgb: np.ndarray,
        depth: np.ndarray,
        intrinsics: IntrinsicsLike,
        camera_pose: np.ndarray | None = None,
    ) -> list[Concept]:
        """The concepts in one frame with their colour, location and distance (7.6);
        location and distance are judged in the reference frame of `camera_pose`."""
        surfaces = self.surfaces(rgb, depth, intrinsics, camera_pose)
        return self.classify([s.features for s in surfaces])

    def classify(self, features: Sequence[np.ndarray] | np.ndarray) -> list[Concept]:
        """The concepts of one frame's feature vectors (a list or an n x 28 matrix), sorted."""
        matrix = np.asarray(features, dtype=float).reshape(-1, len(FEATURE_NAMES))
        return sorted(d.concept for d in self.templates.classify(matrix))

    def save(self, path: str | os.PathLike) -> None:
        """The templates; the perception config is not saved (give the same one to load)."""
        self.templates.save(path)

    @classmethod
    def load(
        cls, path: str | os.PathLike, config: PerceptionConfig | None = None
    ) -> SymbolPerception:
        return cls(ConceptTemplates.load(path), config)


def frame_surfaces(
    rgb: np.ndarray,
    depth: np.ndarray,
    intrinsics: IntrinsicsLike,
    config: PerceptionConfig,
    camera_pose: np.ndarray | None = None,
) -> list[Surface]:
    """`segment`, except that a frame that sees nothing (no finite depth: the camera looked
    past the concept in the empty place) has no surfaces rather than being an error."""
    try:
        return segment(depth, rgb, intrinsics, config, camera_pose)
    except DepthImageError as error:
        if error.problem is DepthProblem.NOT_FINITE:
            return []
        raise


def train(
    samples: Iterable[Sample],
    config: PerceptionConfig | None = None,
    templates: ConceptTemplates | None = None,
) -> SymbolPerception:
    """Templates from training samples of one concept each (7.1, 7.5); a sample whose frame
    shows no surface is skipped, as is one whose ground truth is not a single concept."""
    config = config or load_config()
    return fit(training_observations(samples, config), config, templates)


Observation = tuple[np.ndarray, str, dict[str, str]]
"""One training frame: its (n, 28) features, its concept's type and its properties' words."""


def training_observations(samples: Iterable[Sample], config: PerceptionConfig) -> list[Observation]:
    """The observations of the samples that show a single concept (the part of `train`
    that perceives)."""
    return [o for o in (observation(s, config) for s in samples) if o is not None]


def observation(sample: Sample, config: PerceptionConfig) -> Observation | None:
    """One training sample's observation, None if its ground truth is not a single concept."""
    rgb, depth, intrinsics, truth, camera_pose = _with_pose(sample)
    truth_concepts = concepts_of(truth)
    if len(truth_concepts) != 1:
        return None
    features = training_features(rgb, depth, intrinsics, config, camera_pose)
    words = truth_concepts[0].to_text()
    return features, words.pop(Facet.TYPE.value), words


def fit(
    observations: Iterable[Observation],
    config: PerceptionConfig,
    templates: ConceptTemplates | None = None,
) -> SymbolPerception:
    """Templates fitted to training observations (7.5), in the given order."""
    features, concepts, properties = [], [], []
    for f, concept, words in observations:
        features.append(f)
        concepts.append(concept)
        properties.append(words)
    t = config.templates
    templates = templates or ConceptTemplates(
        bandwidth=t.bandwidth,
        match_sigma=t.match_sigma,
        presence_sigma=t.presence_sigma,
        n_neighbors=t.neighbours,
        instance_radius=t.instance_radius,
        max_instances=t.max_instances,
        vote_radius=t.vote_radius,
        random_state=t.random_state,
    )
    return SymbolPerception(templates.fit(features, concepts, properties), config)


def training_features(
    rgb: np.ndarray,
    depth: np.ndarray,
    intrinsics: IntrinsicsLike,
    config: PerceptionConfig,
    camera_pose: np.ndarray | None = None,
) -> np.ndarray:
    """The (n, 28) features of one frame."""
    surfaces = frame_surfaces(rgb, depth, intrinsics, config, camera_pose)
    return np.array([s.features for s in surfaces], dtype=float).reshape(-1, len(FEATURE_NAMES))


@dataclasses.dataclass
class Evaluation:
    """Exact-match rate of the symbol sets (7.7) and the confusion counts behind it."""

    samples: int = 0
    exact: int = 0
    concept_confusion: dict[str, np.ndarray] = dataclasses.field(default_factory=dict)
    """Per concept type a 2 x 2 matrix: rows truth absent / present, columns predicted."""
    property_confusion: dict[str, dict[tuple[str, str], int]] = dataclasses.field(
        default_factory=dict
    )
    """Per property counts of (true value, predicted value) over the pairs of a true and a
    predicted concept of the same type."""
    perceived: list[list[Concept]] = dataclasses.field(default_factory=list)
    """What was perceived in each sample, in order: the symbols the experiments with
    symbol perception use."""

    @classmethod
    def for_classes(cls, classes: Iterable[str]) -> Evaluation:
        """An empty evaluation with a confusion matrix for each concept class."""
        return cls(concept_confusion={c: np.zeros((2, 2), dtype=int) for c in classes})

    @property
    def exact_match(self) -> float:
        return self.exact / self.samples if self.samples else float("nan")

    def property_accuracy(self) -> dict[str, float]:
        """Per property the share of same-type (truth, prediction) pairs that agree."""
        return {
            name: sum(n for (t, p), n in counts.items() if t == p) / sum(counts.values())
            for name, counts in sorted(self.property_confusion.items())
        }

    def add(self, truth: list[Concept], predicted: list[Concept]) -> bool:
        self.samples += 1
        self.perceived.append(list(predicted))
        hit = sorted(truth) == sorted(predicted)
        self.exact += hit
        true_types = {c.type.value for c in truth}
        predicted_types = {c.type.value for c in predicted}
        for kind in true_types | predicted_types | set(self.concept_confusion):
            matrix = self.concept_confusion.setdefault(kind, np.zeros((2, 2), dtype=int))
            matrix[int(kind in true_types), int(kind in predicted_types)] += 1
        for t, p in _pairs(truth, predicted):
            true_words, predicted_words = t.to_text(), p.to_text()
            for name in PROPERTIES:
                counts = self.property_confusion.setdefault(name, {})
                key = (true_words[name], predicted_words[name])
                counts[key] = counts.get(key, 0) + 1
        return hit


def evaluate(perception: SymbolPerception, samples: Iterable[Sample]) -> Evaluation:
    """Perceive every sample and compare its symbol set with the ground truth (7.7)."""
    result = Evaluation.for_classes(perception.templates.classes_)
    for rgb, depth, intrinsics, truth, camera_pose in map(_with_pose, samples):
        result.add(concepts_of(truth), perception.perceive(rgb, depth, intrinsics, camera_pose))
    return result


def _with_pose(sample: Sample) -> _PosedSample:
    """A sample as a 5-tuple: a 4-tuple has no camera pose (the nominal mounting)."""
    return cast(_PosedSample, tuple(sample) if len(sample) == 5 else (*sample, None))


def _pairs(
    truth: Iterable[Concept], predicted: Iterable[Concept]
) -> Iterator[tuple[Concept, Concept]]:
    """Same-type pairs, each truth with the unused prediction agreeing on most properties."""
    unused = list(predicted)
    for t in truth:
        same = [p for p in unused if p.type == t.type]
        if not same:
            continue
        best = max(same, key=lambda p: sum(getattr(p, n) == getattr(t, n) for n in PROPERTIES))
        unused.remove(best)
        yield t, best


def concepts_of(truth: Any) -> list[Concept]:
    """The concepts of a ground truth: an object with ``.concepts`` (rs_exp's GroundTruth),
    or an iterable of concepts or of their words by facet (`Concept.from_text`)."""
    items: Iterable[Any] = getattr(truth, "concepts", truth)
    return [c if isinstance(c, Concept) else Concept.from_text(c) for c in items]
