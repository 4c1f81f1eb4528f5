"""Per-stage profile of symbol perception: where a frame's milliseconds go.

The core times its stages (`rs_symbol_grounding.perception.segment_timed`), the templates
theirs (`ConceptTemplates.classify(times=...)`); ``other`` is the rest of the frame (the
Python wrapper, input checks, arrays crossing the binding). `benchmark` prints the table
with ``--profile``; the medians are over the frames, per variant.
"""

from __future__ import annotations

import time
from collections.abc import Iterable
from typing import TYPE_CHECKING

import numpy as np

from rs_symbol_grounding.perception import IntrinsicsLike, segment_timed
from rs_symbol_grounding.pipeline import SymbolPerception

if TYPE_CHECKING:
    from rs_exp.perception.samples import PerceptionSample

STAGES: tuple[str, ...] = (
    "conversion",
    "normals",
    "region_growing",
    "features",
    "template_matching",
    "property_knn",
    "other",
    "total",
)
"""The profile's rows: the core's four stages, the templates' two, the rest, the sum."""


def frame_profile(
    perception: SymbolPerception,
    rgb: np.ndarray,
    depth: np.ndarray,
    intrinsics: IntrinsicsLike,
    camera_pose: np.ndarray | None,
) -> dict[str, float]:
    """The milliseconds of each stage of perceiving one frame (`STAGES`)."""
    start = time.perf_counter()
    times = dict.fromkeys(STAGES, 0.0)
    if np.isfinite(np.asarray(depth)).any():
        surfaces, core = segment_timed(depth, rgb, intrinsics, perception.config, camera_pose)
        times.update(core)
        features = np.array([s.features for s in surfaces], dtype=float).reshape(-1, 28)
        perception.templates.classify(features, times=times)
    times["total"] = 1000.0 * (time.perf_counter() - start)
    times["other"] = times["total"] - sum(times[s] for s in STAGES[:-2])
    return times


def median_profile(
    perception: SymbolPerception, frames: Iterable[PerceptionSample]
) -> dict[str, float]:
    """Per stage the median over the frames (samples ``(rgb, depth, k, truth, pose)``)."""
    rows = [frame_profile(perception, rgb, d, k, pose) for rgb, d, k, _, pose in frames]
    return {s: float(np.median([r[s] for r in rows])) for s in STAGES}


def profile_table(profiles: dict[str, dict[str, float]]) -> str:
    """A markdown table, a column of milliseconds per variant and the plain/filtered ratio."""
    names = list(profiles)
    lines = [
        "| stage | " + " | ".join(f"{n} ms" for n in names) + " | ratio |",
        "|---|" + "---|" * (len(names) + 1),
    ]
    for stage in STAGES:
        values = [profiles[n][stage] for n in names]
        ratio = values[-1] / values[0] if len(values) > 1 and values[0] > 0 else float("nan")
        cells = " | ".join(f"{v:.2f}" for v in values)
        lines.append(f"| {stage} | {cells} | {ratio:.1f} |")
    return "\n".join(lines)
