"""Concepts and scenes as rs_msgs messages and back: the one conversion every node uses.

A concept of the vocabulary (`rs_util.concepts.Concept`) travels as ``rs_msgs/Concept``: its
type, a ``ConceptProperty`` per known property (the facet's name as kind: colour, location,
distance; `Concept.to_text`), a pose and a confidence. A scene is a list of them: in
``rs_msgs/SymbolicRepresentation`` with the sentence it reads as, in ``rs_msgs/Heard`` and in
``rs_msgs/GroundTruth``. As ``sensor_msgs.point_cloud2`` sits beside ``sensor_msgs``, this
module sits beside the generated messages, and needs neither rospy nor a master::

    publisher.publish(representation_msg(concepts, header))   # perception, the simulator
    concepts = concepts_of(message)                             # any message with concepts
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import Any

from geometry_msgs.msg import Point, Pose, Quaternion

from rs_msgs.msg import Concept as ConceptMsg
from rs_msgs.msg import ConceptProperty, SymbolicRepresentation
from rs_util.concepts import PROPERTIES, Concept, Facet, VocabularyError, sentence_of

PROPERTY_KINDS: tuple[str, ...] = tuple(facet.value for facet in PROPERTIES)
"""The kinds of ``rs_msgs/ConceptProperty`` that name a property facet."""

OtherKind = Callable[[str], None]
"""Told the kind of a property that names no facet (``shine``); the property is skipped."""


def concept_msg(concept: Concept, pose: Pose | None = None, confidence: float = 1.0) -> ConceptMsg:
    """``rs_msgs/Concept`` of a concept: its type and known properties, ``pose`` (identity
    when None) and ``confidence`` (1.0: ground truth)."""
    words = concept.to_text()
    message = ConceptMsg(
        type=words.pop(Facet.TYPE.value),
        confidence=float(confidence),
        properties=[ConceptProperty(kind=kind, value=value) for kind, value in words.items()],
    )
    if pose is None:
        message.pose.orientation.w = 1.0
    else:
        message.pose = pose
    return message


def concept_of(message: Any, other_kind: OtherKind | None = None) -> Concept:
    """The concept of an ``rs_msgs/Concept``. A property of another kind than a facet's is a
    `VocabularyError` naming it, or, with ``other_kind``, told to it and skipped (a
    perception that says more than the vocabulary has words for)."""
    words = {Facet.TYPE.value: message.type}
    for prop in message.properties:
        if prop.kind not in PROPERTY_KINDS:
            if other_kind is None:
                raise VocabularyError(
                    f"a concept property has the kind '{prop.kind}' (known: "
                    f"{', '.join(PROPERTY_KINDS)})",
                    prop.kind,
                )
            other_kind(prop.kind)
            continue
        words[prop.kind] = prop.value
    return Concept.from_text(words)


def concepts_of(message: Any, other_kind: OtherKind | None = None) -> list[Concept]:
    """The concepts of a message that has them (``SymbolicRepresentation``, ``Heard``,
    ``GroundTruth``), in its order; see `concept_of`."""
    return [concept_of(concept, other_kind) for concept in message.concepts]


def representation_msg(
    concepts: Iterable[Concept],
    header: Any,
    sentence: str | None = None,
    positions: Iterable[Sequence[float] | None] | None = None,
    confidences: Iterable[float] | None = None,
) -> SymbolicRepresentation:
    """``rs_msgs/SymbolicRepresentation`` of a scene: ``header`` (the stamp of what was seen,
    the frame of the poses), the sentence the concepts read as (default `sentence_of`), and
    each concept's position (x, y, z: its centroid, with the identity orientation) and
    confidence when given."""
    concepts = list(concepts)
    positions = list(positions) if positions is not None else [None] * len(concepts)
    confidences = list(confidences) if confidences is not None else [1.0] * len(concepts)
    message = SymbolicRepresentation(
        header=header, sentence=sentence_of(concepts) if sentence is None else sentence
    )
    for concept, position, confidence in zip(concepts, positions, confidences, strict=True):
        pose = None if position is None else position_pose(position)
        message.concepts.append(concept_msg(concept, pose, confidence))
    return message


def position_pose(position: Sequence[float]) -> Pose:
    """The pose of a position (x, y, z) with the identity orientation."""
    values = [float(v) for v in position]
    if len(values) != 3:
        raise ValueError(f"a position is three numbers (x, y, z), got {values}")
    x, y, z = values
    return Pose(position=Point(x, y, z), orientation=Quaternion(0.0, 0.0, 0.0, 1.0))
