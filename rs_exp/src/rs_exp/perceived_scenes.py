"""The scenes symbol perception found in the dataset's failures (``perceived.json``), checked.

The file is written by ``python -m rs_exp.perception.dataset_run`` (the main job runs it):
one list per dataset situation, in situation order, of the concepts perceived in its
images, each by its words (``{"type": "ball", "colour": "red", ...}``). A file that is not
that, or that holds another number of situations than the dataset, is refused naming the
situation, the concept and the field.
"""

from __future__ import annotations

import os
from collections.abc import Mapping

from rs_util.cli import InputError
from rs_util.concepts import Concept, VocabularyError
from rs_util.input_files import load_json

MAKE_IT = "symbol perception writes it: python -m rs_exp.perception.dataset_run (or the main job)"


def read_perceived_scenes(path: str | os.PathLike, n_situations: int) -> list[list[Concept]]:
    """The perceived concepts of each of the ``n_situations`` situations in the file."""
    where = os.fspath(path)
    if not os.path.isfile(where):
        raise InputError(f"{where}: no perceived scenes; {MAKE_IT}")
    document = load_json(where)
    if not isinstance(document, list):
        raise InputError(f"{where}: expected a list of scenes, got {type(document).__name__}")
    if len(document) != n_situations:
        raise InputError(
            f"{where}: holds {len(document)} scenes, the dataset {n_situations} situations; "
            + MAKE_IT
        )
    return [_scene(scene, f"{where}: situation {i}") for i, scene in enumerate(document)]


def _scene(scene: object, where: str) -> list[Concept]:
    if not isinstance(scene, list):
        raise InputError(f"{where}: expected a list of concepts, got {type(scene).__name__}")
    concepts = []
    for j, words in enumerate(scene):
        if not isinstance(words, Mapping):
            raise InputError(
                f"{where}, concept {j}: expected a mapping of words, got {type(words).__name__}"
            )
        try:
            concepts.append(Concept.from_text(words))
        except (VocabularyError, TypeError) as error:
            raise InputError(f"{where}, concept {j}: {error}") from None
    return concepts
