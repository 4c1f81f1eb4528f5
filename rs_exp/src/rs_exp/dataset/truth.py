"""The ground truth of a sample as plain data: what the index lists and a bag records.

Each concept (`rs_util.concepts.Concept`) comes with its pose and the pixels that show it
(`ConceptTruth`). A concept's pose is in the robot's ``base_link`` frame (as in
``rs_msgs/Concept``), exact:
the pose it was rendered at, noise included. The robot's pose is in the world frame of the
simulator; the camera's pose is its optical frame in ``base_link``, so that a concept's pose
projects into the image without a transform tree.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any, cast

from rs_util.concepts import Concept, Facet, label_of, sentence_of

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]
"""x, y, z, w."""


@dataclasses.dataclass(frozen=True)
class Pose3D:
    """A position and an orientation quaternion (x, y, z, w)."""

    position: Vec3
    orientation: Quat

    def to_dict(self) -> dict[str, list[float]]:
        return {"position": list(self.position), "orientation": list(self.orientation)}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Pose3D:
        return cls(
            cast(Vec3, tuple(map(float, data["position"]))),
            cast(Quat, tuple(map(float, data["orientation"]))),
        )


@dataclasses.dataclass(frozen=True)
class ConceptTruth:
    """One concept of a sample with its exact pose and how much of it the image shows."""

    concept: Concept
    pose: Pose3D
    """In base_link; the model's origin, on the floor under its centre."""
    pixels: int = 0
    """Pixels of the colour image that show it (0: outside the view or hidden)."""

    def to_dict(self) -> dict[str, Any]:
        """The concept's words by facet (`Concept.to_text`), its pose and pixels."""
        return {**self.concept.to_text(), "pose": self.pose.to_dict(), "pixels": self.pixels}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> ConceptTruth:
        concept = Concept.from_text({facet.value: data[facet.value] for facet in Facet})
        return cls(concept, Pose3D.from_dict(data["pose"]), int(data["pixels"]))


@dataclasses.dataclass(frozen=True)
class GroundTruth:
    """Everything known about one sample that a recoverer must not see (thesis 3.8)."""

    kind: str
    """``failure`` or ``training`` (`rs_exp.dataset.plan.SampleKind`)."""
    index: int
    place: str
    """``west``, ``south``, ``east`` or ``empty``."""
    placed: tuple[ConceptTruth, ...]
    robot_pose: Pose3D
    camera_pose: Pose3D
    frame_id: str
    """The camera's optical frame, the frame of the images."""
    overlap: float = 0.0
    """Deepest interpenetration of two concepts in metres (noisy poses, docs/simulator.md)."""
    redraws: int = 0
    """Times the pose noise was drawn again before every concept showed
    (`rs_exp.dataset.render.Visibility`); 0: the plan's first draw."""

    @property
    def concepts(self) -> tuple[Concept, ...]:
        """What the sample shows, without the poses."""
        return tuple(truth.concept for truth in self.placed)

    @property
    def label(self) -> str:
        """The sorted concept labels, or ``nothing``: `rs_exp.situations.Situation.label`."""
        return label_of(self.concepts)

    @property
    def sentence(self) -> str:
        """What the robot is told, e.g. "There is a distant green ball on the left."."""
        return sentence_of(self.concepts)

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "index": self.index,
            "place": self.place,
            "label": self.label,
            "sentence": self.sentence,
            "concepts": [truth.to_dict() for truth in self.placed],
            "robot_pose": self.robot_pose.to_dict(),
            "camera_pose": self.camera_pose.to_dict(),
            "frame_id": self.frame_id,
            "overlap": self.overlap,
            "redraws": self.redraws,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> GroundTruth:
        return cls(
            str(data["kind"]),
            int(data["index"]),
            str(data["place"]),
            tuple(ConceptTruth.from_dict(c) for c in data["concepts"]),
            Pose3D.from_dict(data["robot_pose"]),
            Pose3D.from_dict(data["camera_pose"]),
            str(data["frame_id"]),
            float(data["overlap"]),
            int(data.get("redraws", 0)),
        )
