"""Settings of the non-symbolic recoverer (``config/non_symbolic.yaml`` holds the defaults).

The same keys serve the YAML file, the ROS parameters of the brain node and the presets
of a method (``non_symbolic/k50``, ``non_symbolic/dynamic,epsilon=0.1``; :mod:`.plugin`).
"""

from __future__ import annotations

import dataclasses
import enum
import os
from collections.abc import Mapping

from rs_behavior_recovery.ground_truth.exploration import (
    ExplorationConfig,
    ExplorationScheme,
    make_exploration,
)
from rs_behavior_recovery.non_symbolic.evidence import StateRule
from rs_behavior_recovery.non_symbolic.features import FeatureConfig
from rs_behavior_recovery.non_symbolic.object_sets import ObjectView, SetWeights
from rs_behavior_recovery.non_symbolic.selection import (
    Criteria,
    ExperienceSelector,
    SelectionMode,
)
from rs_behavior_recovery.non_symbolic.views import KinConfig, View


class ValueRule(enum.Enum):
    """Where a decision's action values come from."""

    NEIGHBOURS = "neighbours"
    """The rewards of the selected most similar experiences (5.2-5.4, the thesis)."""
    DISCOVERED_STATES = "discovered_states"
    """The rewards of the failure's discovered state (:mod:`.discovery`)."""
    VIEWS = "views"
    """Discovered states in several views, the best-predicting one deciding (:mod:`.views`)."""
    OBJECTS = "objects"
    """Discovered states on segment sets in views of the scene (:mod:`.objects_batch`)."""


@dataclasses.dataclass(frozen=True)
class NonSymbolicConfig:
    """Features, experience selection and exploration; the defaults are the thesis's."""

    exploration: ExplorationConfig = dataclasses.field(default_factory=ExplorationConfig)
    """Thesis 4.6: epsilon-greedy (0.05) for the non-symbolic recoverer."""
    rule: ValueRule = ValueRule.NEIGHBOURS
    """neighbours (the thesis: selection, then exploration) or discovered_states."""
    selection: SelectionMode = SelectionMode.DYNAMIC
    """dynamic (5.4, appendix A), fixed (k nearest) or all (k = N)."""
    k: int = 10
    """Experiences used by ``selection: fixed`` (figure 5.4 shows 10 and 50)."""
    window: int = 10
    """Appendix A's sliding window m."""
    min_experiences: int = 10
    """Dynamic selection starts with this many experiences; before, all are used."""
    threshold: float = 1.0
    """Appendix A step 6: the walk ends when the normalised distance exceeds this."""
    criteria: Criteria = Criteria.BOTH
    """Cut-off criteria of 5.4 in use; both, the lower winning, is the thesis's."""
    radius: float = 0.1
    """``rule: discovered_states``: a failure farther than this (Euclidean) from every
    stored snapshot opens a new state."""
    pool_k: int = 0
    """``rule: discovered_states``: also count the rewards of this many nearest snapshots
    of any state (0: the state's own alone)."""
    views: str = "hue+near_hue"
    """``rule: views``: the views of the hue x depth vector, ``+``-separated (joint,
    depth, hue, near, near_hue; with ``features.kind: hue_depth_doorway`` also door,
    door_depth, door_hue, door_near_hue of what stands in front of the doorway), each
    optionally ``view:radius``; the first wins ties."""
    kin: bool = False
    """``rule: views``: a young discovered state takes its kin's guidance (the same
    snapshot's state in another view, else the state it was opened beside): the kin's best
    first among its untried solutions, and the kin's record for those it has not tried
    once its own best agrees (docs/non_symbolic.md)."""
    kin_tries: int = 3
    """``kin``: tries of the kin's best solution before its record is taken."""
    kin_rate: float = 0.75
    """``kin``: the least success rate of the kin's best solution for its record to be
    taken."""
    object_views: str = "scene+front+front_shape:0.18"
    """``rule: objects``: the views of the segment sets, ``+``-separated (scene: every
    segment; door: those in front of the doorway; front: the one of them nearest the robot;
    front_shape: that one without its colour), each optionally ``view:bandwidth``; the
    first wins ties."""
    state_rule: StateRule = StateRule.EVIDENCE
    """``rule: objects``: a failure's state by the evidence of every stored snapshot
    (:mod:`.evidence`) or by the nearest within ``radius``."""
    bandwidth: float = 0.3
    """``state_rule: evidence``: the kernel's width, in matching-distance units."""
    concentration: float = 0.5
    """``state_rule: evidence``: a new state's evidence (the process's alpha)."""
    set_weights: SetWeights = dataclasses.field(default_factory=SetWeights)
    """``rule: objects``: how a segment's descriptor counts in the matching."""
    features: FeatureConfig = dataclasses.field(default_factory=FeatureConfig)
    """The feature set (grid450: the histograms of 5.1, 450 values; hue_depth; or
    hue_depth_doorway)."""
    prefix: int = 128
    """Robot: how many nearest experiences are ordered first; more only when needed."""
    situation_features: str = ""
    """Experiments: a ``.npy`` file of one feature vector per dataset situation, (2340, F);
    empty: the workspace's file of the feature set."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "rule", ValueRule(self.rule))
        object.__setattr__(self, "state_rule", StateRule(self.state_rule))
        self.object_view_list()  # validates the object views
        if not self.bandwidth > 0 or not self.concentration > 0:
            raise ValueError("need bandwidth > 0 and concentration > 0")
        self.selector()  # validates the selection values
        make_exploration(self.exploration)
        if not self.radius > 0:
            raise ValueError(f"radius must be positive, got {self.radius}")
        self.view_list()  # validates the views
        if self.pool_k < 0:
            raise ValueError(f"pool_k must be >= 0, got {self.pool_k}")
        if self.kin_tries < 1:
            raise ValueError(f"kin_tries must be >= 1, got {self.kin_tries}")
        if not 0 <= self.kin_rate <= 1:
            raise ValueError(f"kin_rate must lie in [0, 1], got {self.kin_rate}")
        if self.prefix < 1:
            raise ValueError(f"prefix must be >= 1, got {self.prefix}")

    def view_list(self) -> tuple[tuple[View, float], ...]:
        """The views of ``rule: views`` and their radii (0: ``radius``)."""
        parts = [part.strip() for part in self.views.split("+") if part.strip()]
        known = ", ".join(view.value for view in View)
        views = []
        for part in parts:
            name, _, radius = part.partition(":")
            if name not in {view.value for view in View}:
                raise ValueError(f"views: unknown view {name!r} (known: {known})")
            try:
                value = float(radius) if radius else 0.0
            except ValueError:
                raise ValueError(f"views: radius of {name!r} is not a number: {radius!r}") from None
            if value < 0:
                raise ValueError(f"views: radius of {name!r} must be positive, got {value}")
            views.append((View(name), value))
        if not views:
            raise ValueError(f"views: name at least one view (known: {known})")
        return tuple(views)

    def object_view_list(self) -> tuple[tuple[ObjectView, float], ...]:
        """The views of ``rule: objects`` and their bandwidths (0: ``bandwidth``)."""
        known = ", ".join(view.value for view in ObjectView)
        views = []
        for part in (part.strip() for part in self.object_views.split("+")):
            if not part:
                continue
            name, _, width = part.partition(":")
            if name not in {view.value for view in ObjectView}:
                raise ValueError(f"object_views: unknown view {name!r} (known: {known})")
            try:
                value = float(width) if width else 0.0
            except ValueError:
                raise ValueError(
                    f"object_views: bandwidth of {name!r} is not a number: {width!r}"
                ) from None
            if value < 0:
                raise ValueError(f"object_views: bandwidth of {name!r} must be positive")
            views.append((ObjectView(name), value))
        if not views:
            raise ValueError(f"object_views: name at least one view (known: {known})")
        return tuple(views)

    def kin_config(self) -> KinConfig | None:
        """The kin's guidance of ``rule: views`` (None: off)."""
        return KinConfig(self.kin_tries, self.kin_rate) if self.kin else None

    def selector(self) -> ExperienceSelector:
        """The experience selection these settings describe."""
        return ExperienceSelector(
            mode=self.selection,
            k=self.k,
            window=self.window,
            min_experiences=self.min_experiences,
            threshold=self.threshold,
            criteria=self.criteria,
        )


def load_non_symbolic_config(
    source: Mapping | str | os.PathLike | None = None,
) -> NonSymbolicConfig:
    """Defaults overridden by a mapping (nested or dotted keys) or a YAML file."""
    from rs_util.config import load_config

    return load_config(NonSymbolicConfig, source)


DISCOVERY = {
    "features.kind": "hue_depth",
    "rule": ValueRule.DISCOVERED_STATES.value,
    "radius": 0.1,
    "pool_k": 0,
    "exploration.scheme": ExplorationScheme.EGREEDY.value,
    "exploration.epsilon": 0.02,
}
"""``discovery``: the heading-invariant features, states discovered from them,
epsilon-greedy (0.02) per state (docs/non_symbolic.md; ``config/discovery.yaml``)."""
VIEWS = {
    **{key: value for key, value in DISCOVERY.items() if key != "pool_k"},
    "features.kind": "hue_depth_doorway",
    "rule": ValueRule.VIEWS.value,
    "views": "hue+door_near_hue:0.08",
    "radius": 0.06,
    "kin": True,
    "kin_tries": 3,
    "kin_rate": 0.75,
}
"""``views``: discovered states in the hue view of the whole snapshot (radius 0.06) and
the near-hue view of what stands in front of the doorway (0.08), the least predictive
log-loss deciding (:mod:`.views`), a young state guided by its kin (:mod:`.kin`);
``config/views.yaml``."""
OBJECTS = {
    "features.kind": "objects",
    "rule": ValueRule.OBJECTS.value,
    "object_views": "scene+front+front_shape:0.18",
    "bandwidth": 0.3,
    "concentration": 0.5,
    "kin": True,
    "state_rule": StateRule.EVIDENCE.value,
    "exploration.scheme": ExplorationScheme.EGREEDY.value,
    "exploration.epsilon": 0.02,
}
"""``objects``: the snapshot's segments (:mod:`.objects`) compared as sets
(:mod:`.object_sets`) in the whole scene and by the segment in front of the doorway
nearest the robot (with and without its colour; bandwidth 0.18 there), states discovered
on evidence (:mod:`.evidence`), the least predictive log-loss deciding
(:mod:`.objects_batch`), a young state guided by its kin (:mod:`.kin`)."""
PRESETS: dict[str, dict] = {
    "dynamic": {"selection": SelectionMode.DYNAMIC.value},
    "all": {"selection": SelectionMode.ALL.value},
    "kN": {"selection": SelectionMode.ALL.value},
    "discovery": DISCOVERY,
    "views": VIEWS,
    "objects": OBJECTS,
}
"""Named presets of a method (``non_symbolic/<name>``): the selections of figure 5.4,
``dynamic``, ``all`` or ``kN`` (k = N, every experience); and ``discovery`` and ``views``,
the recoverers beyond the thesis. ``k<number>`` is :func:`fixed_selection`; the
exploration schemes name presets too (``non_symbolic/ie``: dynamic selection with it)."""


def fixed_selection(k: int) -> dict:
    """``k<number>``: the ``k`` most similar experiences (fixed selection, figure 5.4)."""
    return {"selection": SelectionMode.FIXED.value, "k": k}
