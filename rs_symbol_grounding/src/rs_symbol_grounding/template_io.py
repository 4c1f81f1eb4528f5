"""Saving and loading `ConceptTemplates`: one .npz file, its header a versioned JSON string."""

from __future__ import annotations

import json
import os
from typing import TYPE_CHECKING, TypeVar

import numpy as np

from rs_util.atomic_files import atomic_output
from rs_util.input_files import parse_json

if TYPE_CHECKING:
    from .templates import ConceptTemplates

_Templates = TypeVar("_Templates", bound="ConceptTemplates")

FORMAT = "rs_symbol_grounding.templates/1"
"""Written into every file; `load_templates` refuses any other."""


def save_templates(templates: ConceptTemplates, path: str | os.PathLike) -> None:
    templates._check_fitted()
    header = {
        "format": FORMAT,
        "params": {
            k: getattr(templates, k)
            for k in (
                "bandwidth",
                "match_sigma",
                "presence_sigma",
                "n_neighbors",
                "instance_radius",
                "max_instances",
                "vote_radius",
                "random_state",
            )
        },
        "classes": list(templates.classes_),
        "properties": list(templates.property_names_),
    }
    arrays = {
        "header": np.array(json.dumps(header)),
        "mean": templates.mean_,
        "scale": templates.scale_,
        "weights": templates.weights_,
        "count_mean": templates.count_mean_,
        "count_std": templates.count_std_,
    }
    for i, c in enumerate(templates.classes_):
        arrays[f"prototypes/{c}"] = templates.prototypes_[i]
        arrays[f"sigma/{c}"] = templates.prototype_sigma_[i]
        for name in templates.property_names_:
            weights, x, values = templates.property_data_[(c, name)]
            arrays[f"property/{c}/{name}/weights"] = weights
            arrays[f"property/{c}/{name}/x"] = x
            arrays[f"property/{c}/{name}/values"] = np.asarray(values, dtype=str)
    with atomic_output(path, "wb") as stream:  # a node reading the file sees it whole
        np.savez_compressed(stream, **arrays)


def load_templates(cls: type[_Templates], path: str | os.PathLike) -> _Templates:
    with np.load(path, allow_pickle=False) as data:
        header = parse_json(str(data["header"]), f"{path} header")
        if header.get("format") != FORMAT:
            raise ValueError(
                f"{path}: not a templates file of format {FORMAT} (found {header.get('format')!r})"
            )
        templates = cls(**header["params"])
        templates.classes_ = tuple(header["classes"])
        templates.property_names_ = tuple(header["properties"])
        templates.mean_, templates.scale_ = data["mean"], data["scale"]
        templates.weights_ = data["weights"]
        templates.count_mean_, templates.count_std_ = data["count_mean"], data["count_std"]
        templates.prototypes_ = [data[f"prototypes/{c}"] for c in templates.classes_]
        templates.prototype_sigma_ = [data[f"sigma/{c}"] for c in templates.classes_]
        templates.property_data_ = {
            (c, n): (
                data[f"property/{c}/{n}/weights"],
                data[f"property/{c}/{n}/x"],
                data[f"property/{c}/{n}/values"],
            )
            for c in templates.classes_
            for n in templates.property_names_
        }
    templates._build_neighbours()
    return templates
