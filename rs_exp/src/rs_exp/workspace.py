"""Where the main job keeps what it generates: ``data/`` and ``results/`` of the workspace.

The workspace is the catkin source space this code runs from (also from its devel space;
both folders are ignored by git there). An install space holds no generated data: from it
the workspace is the current directory. ``RS_WORKSPACE`` names another folder in either case.
Everything the experiments derive from the dataset (the non-symbolic features of every
situation, the perceived symbols) is cached under ``data/`` beside the dataset it came from,
so that a second run of the main job reuses it.
"""

from __future__ import annotations

import os
from pathlib import Path

from rs_util.files import source_space

WORKSPACE_VARIABLE = "RS_WORKSPACE"
"""The folder of ``data/`` and ``results/`` when it is not the default."""


def workspace_root() -> Path:
    """``$RS_WORKSPACE``, else the source space holding this package, else (run from an install
    space) the current directory."""
    if os.environ.get(WORKSPACE_VARIABLE):
        return Path(os.environ[WORKSPACE_VARIABLE])
    return source_space() or Path.cwd()


def data_dir() -> Path:
    """``<workspace>/data``: the dataset and what is derived from it."""
    return workspace_root() / "data"


def dataset_dir(variant: str | None = None) -> Path:
    """The RGBD failure dataset of ``rosrun rs_exp generate_dataset``.

    A ``variant`` is a dataset generated with other settings beside the thesis's, in
    ``data/dataset_<variant>`` (``facing``: the robot without heading noise, docs/dataset.md).
    """
    return data_dir() / ("dataset" + _suffix(variant))


def dataset_metrics_path() -> Path:
    """The ``dataset.*`` metrics of the generation run that made the dataset."""
    return data_dir() / "dataset_metrics.csv"


def situation_features_path(variant: str | None = None, kind: str = "grid450") -> Path:
    """The non-symbolic feature vector of every failure situation, ``(2340, 450)`` .npy
    (of the dataset ``variant``, if given: ``situation_features_<variant>.npy``); a feature
    set other than the thesis's ``grid450`` adds its name (``..._hue_depth.npy``)."""
    kind_suffix = "" if kind == "grid450" else f"_{kind}"
    return data_dir() / "features" / f"situation_features{_suffix(variant)}{kind_suffix}.npy"


def perception_dir() -> Path:
    """Symbol perception trained on the dataset: ``templates.npz``, ``evaluation.json``."""
    return data_dir() / "perception"


def perceived_path() -> Path:
    """The concepts symbol perception found in every failure situation (JSON, in order)."""
    return perception_dir() / "perceived.json"


def real_depth_dir() -> Path:
    """Public labelled Kinect recordings (mOSD of PCL's data repository, fetched by hand:
    `rs_exp.perception.real_depth`): ``data/mOSD/{learn,test}``."""
    return data_dir() / "mOSD"


def results_dir() -> Path:
    """``<workspace>/results``: figures, tables and the report."""
    return workspace_root() / "results"


def _suffix(variant: str | None) -> str:
    if not variant:
        return ""
    if not variant.replace("_", "").isalnum():
        raise ValueError(f"a dataset variant is a plain name like 'facing', got {variant!r}")
    return f"_{variant}"
