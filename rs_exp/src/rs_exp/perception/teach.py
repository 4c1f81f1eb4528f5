"""Teach symbol perception on a real camera from a lessons file, and check what it learned.

    rosrun rs_exp teach_perception --lessons taught.yaml --out data/taught.npz \
        [--config rs_symbol_grounding/config/kinect.yaml] [--check held_out.yaml]
    roslaunch rs_symbol_grounding symbol_perception.launch templates:=data/taught.npz \
        config:=$(rospack find rs_symbol_grounding)/config/kinect.yaml reference_frame:=

The lessons (`rs_symbol_grounding.teaching`: a frame, the pixel pointed at, what the teacher
said, "this is a red box") are perceived with the camera's profile, the node's own surfaces
and objects, and fitted into templates (7.5) with `TAUGHT_TEMPLATES`; the templates file is
what the ``symbol_perception`` node loads. ``--check`` perceives the frames of another
lessons file with the new templates and prints, per lesson, what the pointed object is
named, and the share named right (type, and type with every taught property).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from pathlib import Path

from rs_symbol_grounding.config import PerceptionConfig, load_config
from rs_symbol_grounding.pipeline import SymbolPerception
from rs_symbol_grounding.teaching import TAUGHT_TEMPLATES, Lesson, load_lessons, named, teach
from rs_util.cli import ArgumentParser, entry_point
from rs_util.concepts import Concept
from rs_util.files import package_path
from rs_util.ontology import Ontology

PROFILE = ("rs_symbol_grounding", "config", "kinect.yaml")
"""The camera profile taught with by default: a Kinect's."""


def ontology() -> Ontology:
    """The words speech understanding and the symbolic recoverer know (their ontology)."""
    from rs_behavior_recovery.symbolic.files import ONTOLOGY_FILE

    return Ontology.from_file(ONTOLOGY_FILE)


def taught_config(profile: str | Path | None) -> PerceptionConfig:
    """The camera's profile with the templates' settings for taught objects on a table."""
    return load_config(profile, TAUGHT_TEMPLATES)


@dataclasses.dataclass(frozen=True)
class Check:
    """What perception named each held-out lesson's object."""

    lessons: Sequence[Lesson]
    perceived: Sequence[Concept | None]

    @property
    def type_accuracy(self) -> float:
        right = sum(
            p is not None and p.type == lesson.concept.type
            for lesson, p in zip(self.lessons, self.perceived, strict=True)
        )
        return right / len(self.lessons)

    @property
    def accuracy(self) -> float:
        """Type and every taught property right."""
        right = sum(
            p is not None
            and all(p.to_text().get(k) == v for k, v in lesson.concept.to_text().items())
            for lesson, p in zip(self.lessons, self.perceived, strict=True)
        )
        return right / len(self.lessons)


def check(perception: SymbolPerception, lessons: Sequence[Lesson]) -> Check:
    return Check(lessons, named(perception, lessons))


def main(argv: list[str] | None = None) -> int:
    return entry_point("teach_perception")(_main)(argv)


def _main(argv: list[str]) -> None:
    parser = ArgumentParser(prog="teach_perception", description=__doc__.split("\n\n")[0])
    parser.add_argument("--lessons", required=True, help="the lessons file (YAML)")
    parser.add_argument("--out", required=True, help="the templates file to write (.npz)")
    parser.add_argument("--config", default=None, help="the camera's profile (default: Kinect)")
    parser.add_argument("--check", default=None, help="a lessons file of held-out frames")
    parser.add_argument("--frames", default=None, help="the frames' folder (default: the files')")
    args = parser.parse_args(argv)
    words = ontology()
    lessons = load_lessons(args.lessons, words, args.frames)
    held_out = load_lessons(args.check, words, args.frames) if args.check else None
    config = taught_config(args.config or package_path(*PROFILE))
    perception = teach(lessons, config)
    perception.save(args.out)
    taught = sorted({lesson.concept.label for lesson in lessons})
    print(
        f"teach_perception: {len(lessons)} lessons of {', '.join(taught)}; templates in {args.out}"
    )
    if held_out is None:
        return
    result = check(SymbolPerception.load(args.out, config), held_out)
    for lesson, perceived in zip(result.lessons, result.perceived, strict=True):
        said = perceived.label if perceived is not None else "nothing"
        print(f"  {lesson.where}: {lesson.concept.label} -> {said}")
    print(
        f"teach_perception: {len(held_out)} held-out lessons: type {result.type_accuracy:.3f}, "
        f"type and properties {result.accuracy:.3f}"
    )
