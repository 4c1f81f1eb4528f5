"""Teaching on a real camera (thesis 7.1 with a person as the teacher): lessons to templates.

In the thesis a training frame shows one concept in the empty place, so every surface of
the frame is that concept. A person teaching a real camera shows a scene and says what is
where: "this is a red box", pointing at it. A **lesson** is one such statement about one
frame: the concept (a sentence, or its words by facet) and, optionally, the pixel pointed
at. The taught observation is then the surfaces of the perceived object at that pixel
(`Surface.object`, the object stage's; a surface alone under region growing); without a
pixel, every surface of the frame (7.1's own rule: one concept in view). The observations
are fitted into templates as any training frames are (`pipeline.fit`, 7.5), so the
`symbol_perception` node loads the result as it loads the simulator's::

    lessons = load_lessons("lessons.yaml", ontology)
    perception = teach(lessons, load_config("config/kinect.yaml"))
    perception.save("taught.npz")
    named(perception, lessons_held_out)     # what perception names each pointed object

A lessons file (YAML)::

    frames: ../data/mOSD             # folder of the frame paths (default: this file's)
    lessons:
      - frame: learn/learn0.pcd      # an organised PCD frame (`recordings`)
        point: [412, 260]            # column, row pointed at; none: the whole frame
        say: this is a red box       # or concept: {type: box, colour: red}

Every lesson names the same properties (the templates classify each of them); a lesson
that names none but the type teaches the type alone.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from rs_util.concepts import Concept, Facet, VocabularyError
from rs_util.input_files import load_yaml
from rs_util.ontology import Ontology, OntologyError
from rs_util.sentence import SentenceError, parse_sentence

from .config import PerceptionConfig
from .perception import FEATURE_NAMES, Surface
from .pipeline import Observation, SymbolPerception, fit, frame_surfaces
from .recordings import LabelledFrame, load_labelled_frame

REACH = 8
"""Pixels a pointed pixel may lie from the surface it means: a finger, or a label written
by hand, misses a small object's edge by a few pixels, and the stride skips pixels."""
TAUGHT_TEMPLATES: Mapping[str, Any] = {
    "templates.max_instances": 0,
    "templates.instance_radius": 0.05,
    "templates.vote_radius": 0.0,
}
"""Template settings for taught objects on a table, beside a perception config's: several
objects of a type in a frame (the arena has one of each), an instance's surfaces within
5 cm of each other (objects on a table stand centimetres apart, not the arena's half
metre), and no vote among neighbouring surfaces (a neighbour is another object)."""
_TEACHING_START = ("this is", "that is", "here is")
"""How a teacher starts a sentence about what they show; it reads as the scene sentence
"there is ..." (`rs_util.sentence`, the grammar speech understanding hears)."""


class LessonError(ValueError):
    """A lessons file that cannot be taught from; the message names the file and field."""


@dataclasses.dataclass(frozen=True)
class Lesson:
    """One statement of a teacher about one frame."""

    frame: Path
    concept: Concept
    point: tuple[int, int] | None = None
    """(column, row) of the pixel pointed at; None: the whole frame shows the concept."""
    where: str = ""
    """The lesson in its file (``lessons.yaml: lessons[3]``), for messages."""


def load_lessons(
    path: str | os.PathLike, ontology: Ontology, frames: str | os.PathLike | None = None
) -> list[Lesson]:
    """The lessons of a lessons file, frame paths under `frames` if given (else under the
    file's ``frames``); `LessonError` naming the field of a bad one, and
    `rs_util.cli.InputError` naming the file when it is not YAML the project reads."""
    path = Path(path)
    data = load_yaml(path)
    if not isinstance(data, Mapping) or "lessons" not in data:
        raise LessonError(f"{path}: a mapping with 'lessons' (a list) expected")
    unknown = sorted(set(data) - {"frames", "lessons"})
    if unknown:
        raise LessonError(f"{path}: unknown key '{unknown[0]}' (keys: frames, lessons)")
    root = Path(frames) if frames is not None else path.parent / str(data.get("frames", "."))
    items = data["lessons"]
    if not isinstance(items, list) or not items:
        raise LessonError(f"{path}: lessons: a non-empty list expected")
    lessons = [
        _lesson(item, root, f"{path}: lessons[{i}]", ontology) for i, item in enumerate(items)
    ]
    check_properties(lessons)
    return lessons


def _lesson(item: Any, root: Path, where: str, ontology: Ontology) -> Lesson:
    if not isinstance(item, Mapping):
        raise LessonError(f"{where}: a mapping expected (frame, point, say or concept)")
    unknown = sorted(set(item) - {"frame", "point", "say", "concept"})
    if unknown:
        raise LessonError(f"{where}: unknown key '{unknown[0]}' (keys: frame, point, say, concept)")
    if not isinstance(item.get("frame"), str):
        raise LessonError(f"{where}.frame: the path of a frame expected")
    frame = root / item["frame"]
    if not frame.is_file():
        raise LessonError(f"{where}.frame: no file {frame}")
    if ("say" in item) == ("concept" in item):
        raise LessonError(f"{where}: exactly one of 'say' (a sentence) or 'concept' expected")
    if "say" in item:
        concept = concept_of_sentence(item["say"], ontology, f"{where}.say")
    else:
        concept = _concept_of_words(item["concept"], f"{where}.concept")
    return Lesson(frame, concept, _point(item.get("point"), f"{where}.point"), where)


def concept_of_sentence(sentence: Any, ontology: Ontology, where: str = "sentence") -> Concept:
    """The one concept a teacher's sentence names: "this is a red box" or any scene
    sentence of the grammar speech understanding hears ("there is a red box")."""
    if not isinstance(sentence, str):
        raise LessonError(f"{where}: a sentence expected, not {sentence!r}")
    text = " ".join(sentence.lower().split())
    for start in _TEACHING_START:
        if text.startswith(start + " "):
            text = "there is" + text[len(start) :]
    try:
        concepts = parse_sentence(text, ontology)
    except (SentenceError, OntologyError, VocabularyError) as error:
        raise LessonError(f"{where}: {sentence!r}: {error}") from None
    if len(concepts) != 1 or concepts[0].type is None:
        raise LessonError(f"{where}: {sentence!r} names {len(concepts)} concepts; one expected")
    return concepts[0]


def _concept_of_words(words: Any, where: str) -> Concept:
    if not isinstance(words, Mapping) or not isinstance(words.get("type"), str):
        raise LessonError(f"{where}: a mapping of words by facet with a 'type' expected")
    try:
        return Concept.from_text(words)
    except (VocabularyError, ValueError) as error:
        raise LessonError(f"{where}: {error}") from None


def _point(value: Any, where: str) -> tuple[int, int] | None:
    if value is None:
        return None
    if (
        not isinstance(value, list)
        or len(value) != 2
        or not all(isinstance(v, int) and not isinstance(v, bool) and v >= 0 for v in value)
    ):
        raise LessonError(f"{where}: [column, row] of pixels (two integers >= 0) expected")
    return int(value[0]), int(value[1])


def check_properties(lessons: Sequence[Lesson]) -> None:
    """Every lesson must name the same properties: the templates classify each of them."""
    first = _named(lessons[0])
    for lesson in lessons[1:]:
        if _named(lesson) != first:
            raise LessonError(
                f"{lesson.where}: names {', '.join(_named(lesson)) or 'no property'} but "
                f"{lessons[0].where} names {', '.join(first) or 'no property'}: every lesson "
                "must name the same properties"
            )


def _named(lesson: Lesson) -> list[str]:
    return sorted(k for k in lesson.concept.to_text() if k != Facet.TYPE.value)


def pointed_surfaces(
    surfaces: Sequence[Surface], width: int, point: tuple[int, int] | None, reach: int = REACH
) -> list[int]:
    """The indices of the surfaces a lesson means: those of the object nearest the pointed
    pixel (within `reach` pixels), every surface without a point; [] when nothing is there."""
    if point is None:
        return list(range(len(surfaces)))
    column, row = point
    nearest, best = -1, float(reach) ** 2
    for index, surface in enumerate(surfaces):
        rows, columns = np.divmod(surface.pixels.astype(np.int64), width)
        d2 = float(np.min((rows - row) ** 2 + (columns - column) ** 2)) if len(rows) else np.inf
        if d2 <= best:
            nearest, best = index, d2
    if nearest < 0:
        return []
    target = surfaces[nearest].object
    if target < 0:
        return [nearest]
    return [i for i, s in enumerate(surfaces) if s.object == target]


def read_frame(path: Path) -> LabelledFrame:
    """A lesson's frame (an organised PCD file); `LessonError` naming it if unreadable."""
    try:
        return load_labelled_frame(path)
    except (ValueError, OSError) as error:
        raise LessonError(f"{path}: {error}") from None


def observations(
    lessons: Iterable[Lesson], config: PerceptionConfig, reach: int = REACH
) -> list[Observation]:
    """The taught observations (features of the meant surfaces, type, property words), in
    lesson order; a lesson whose point meets no surface is an error naming it."""
    frames: dict[Path, tuple[LabelledFrame, list[Surface]]] = {}
    out: list[Observation] = []
    for lesson in lessons:
        if lesson.frame not in frames:
            frame = read_frame(lesson.frame)
            surfaces = frame_surfaces(frame.rgb, frame.depth, frame.intrinsics, config)
            frames[lesson.frame] = frame, surfaces
        frame, surfaces = frames[lesson.frame]
        meant = pointed_surfaces(surfaces, frame.depth.shape[1], lesson.point, reach)
        if not meant:
            raise LessonError(
                f"{lesson.where}.point: no surface within {reach} pixels of {lesson.point} "
                f"in {lesson.frame.name}"
            )
        features = np.array([surfaces[i].features for i in meant], dtype=float)
        words = lesson.concept.to_text()
        out.append((features.reshape(-1, len(FEATURE_NAMES)), words.pop("type"), words))
    return out


def teach(
    lessons: Sequence[Lesson], config: PerceptionConfig, reach: int = REACH
) -> SymbolPerception:
    """Templates fitted to the lessons' observations (7.5): what the node then loads.
    `config.templates` sets the templates (see `TAUGHT_TEMPLATES` for objects on a table)."""
    return fit(observations(lessons, config, reach), config)


def named(
    perception: SymbolPerception, lessons: Iterable[Lesson], reach: int = REACH
) -> list[Concept | None]:
    """Per lesson what perception names the pointed object as: the concept of the detection
    (7.6) that holds most of its surfaces, None when no detection holds one."""
    out: list[Concept | None] = []
    for lesson in lessons:
        frame = read_frame(lesson.frame)
        surfaces = perception.surfaces(frame.rgb, frame.depth, frame.intrinsics)
        meant = set(pointed_surfaces(surfaces, frame.depth.shape[1], lesson.point, reach))
        detections = perception.templates.classify(np.array([s.features for s in surfaces]))
        held = [(len(meant.intersection(d.surfaces)), d.concept) for d in detections]
        held = [h for h in held if h[0] > 0]
        out.append(max(held, key=lambda h: h[0])[1] if held else None)
    return out
