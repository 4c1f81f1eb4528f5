"""The thesis figures to reproduce, as data: scenarios x methods, and what the thesis says.

A new figure is one more :class:`FigureSpec` in :data:`FIGURES`; the runner, the plots,
``summary.csv`` and ``REPORT.md`` all follow from it.
"""

from __future__ import annotations

import dataclasses

from rs_exp.methods import Method


@dataclasses.dataclass(frozen=True)
class Claim:
    """What the thesis reports for one curve (SPEC 10), and the range that agrees with it."""

    scenario: str
    method: str
    thesis: str
    """The thesis's statement, shown beside the measured final mean."""
    low: float = 0.0
    high: float = 1.0
    """Final means within ``[low, high]`` count as agreeing."""

    def agrees(self, final_mean: float) -> bool:
        return self.low <= final_mean <= self.high


@dataclasses.dataclass(frozen=True)
class FigureSpec:
    """One figure: a panel per scenario, a curve per method."""

    key: str
    """Name in files and ``summary.csv``, e.g. ``fig4.1``."""
    title: str
    scenarios: tuple[str, ...]
    methods: tuple[Method, ...]
    claims: tuple[Claim, ...] = ()
    reference: str = ""
    """Method the others are compared with by Welch's t-test (SPEC 4)."""
    note: str = ""
    """Markdown shown under the figure in the report."""
    shows_learned_rules: bool = False
    """The report shows, per scenario, what the symbolic recoverer learned of its rules
    over the scene (`rs_exp.learned_rules`)."""

    @property
    def needs_perception(self) -> bool:
        """Does a curve use perceived symbols (trained and evaluated on the dataset)?"""
        return any(method.perceives for method in self.methods)

    @property
    def needs_dataset(self) -> bool:
        """Does a curve compare recorded sensor data (the RGBD dataset's features)?"""
        return any(method.needs_dataset for method in self.methods)

    @property
    def dataset_variants(self) -> tuple[str, ...]:
        """The dataset variants whose features a curve compares (``dataset=<name>``)."""
        return tuple(sorted({m.dataset for m in self.methods if m.dataset is not None}))


def _ground_truth(*presets: str) -> tuple[Method, ...]:
    return tuple(Method("ground_truth", preset) for preset in presets)


FIG_4_1 = FigureSpec(
    key="fig4.1",
    title="Figure 4.1: ground-truth recovery, exploration schemes",
    scenarios=("scenario1", "scenario2", "scenario3"),
    methods=_ground_truth("naive25", "naive100", "egreedy", "ie"),
    reference="ground_truth/egreedy",
    claims=(
        Claim("scenario1", "ground_truth/naive25", "> 0.8 (all schemes)", 0.8),
        Claim("scenario1", "ground_truth/naive100", "> 0.8 (all schemes)", 0.8),
        Claim("scenario1", "ground_truth/egreedy", "> 0.8, stays below 1.0", 0.8, 0.99),
        Claim("scenario1", "ground_truth/ie", "reaches 1.0", 0.97),
        Claim("scenario3", "ground_truth/egreedy", "≈ 0.315 (table 8.1)", 0.2, 0.45),
    ),
    note=(
        "Thesis 4.5: all schemes exceed 0.8 in scenario 1, IE reaches 1.0, ε-greedy stays "
        "below 1.0 (5% random choices); scenarios 2 and 3 are much harder (more states). "
        "Thesis 4.6 calls IE the best scheme overall: compare the scenario 3 rows, where "
        "each new full-scene state costs IE two tries of every solution."
    ),
)

NAIVE_LEARNING = FigureSpec(
    key="naive-learning",
    title="Naive: learning on while exploiting vs. frozen after training (scenario 1)",
    scenarios=("scenario1",),
    methods=_ground_truth(
        "naive25", "naive25,keep_learning=false", "naive100", "naive100,keep_learning=false"
    ),
    reference="ground_truth/naive25",
    note=(
        "After its N random attempts the Naive scheme only exploits (SPEC 5); by default "
        "it keeps updating the means of what it exploits. `keep_learning=false` freezes "
        "them after training, the strictest reading of the thesis: with N = 25 that "
        "leaves the best solution untried in about one state in five."
    ),
)


def _methods(*names: str) -> tuple[Method, ...]:
    return tuple(Method.parse(name) for name in names)


FIG_5_3 = FigureSpec(
    key="fig5.3",
    title="Figure 5.3: non-symbolic recovery against ground truth",
    scenarios=("scenario1", "scenario2", "scenario3"),
    methods=_methods("non_symbolic/dynamic", "ground_truth/egreedy"),
    reference="ground_truth/egreedy",
    claims=(
        Claim("scenario1", "non_symbolic/dynamic", "below ground truth (clearly)", 0.0, 0.93),
        Claim(
            "scenario3", "non_symbolic/dynamic", "0.535 (table 8.1), above ground truth", 0.385, 1.0
        ),
    ),
    note=(
        "Thesis 5.5: the non-symbolic recoverer, comparing the 450-value RGBD histograms "
        "of the recorded snapshots with dynamic k (appendix A) and ε-greedy, learns "
        "slower than ground truth where states are few (scenario 1) and better where "
        "the ground-truth states are too many to learn (scenario 3). Features: "
        "`rosrun rs_exp situation_features` over the dataset."
    ),
)

FIG_5_4 = FigureSpec(
    key="fig5.4",
    title="Figure 5.4: experience selection, incremental failure states",
    scenarios=("incremental",),
    methods=_methods(
        "non_symbolic/dynamic", "non_symbolic/k10", "non_symbolic/k50", "non_symbolic/kN"
    ),
    reference="non_symbolic/dynamic",
    claims=(Claim("incremental", "non_symbolic/dynamic", "≈ 0.9, best of all", 0.7),),
    note=(
        "Thesis 5.5.1: a new failure state every 70 attempts; dynamic k should beat every "
        "fixed k. SPEC 6 names the known limit of appendix A as written: k never drops "
        "below the window m, so a state with fewer than m experiences of its own is mixed "
        "with its neighbours; see docs/non_symbolic.md."
    ),
)

FIG_6_1 = FigureSpec(
    key="fig6.1",
    title="Figure 6.1: the Bayesian approach over symbols against ground truth",
    scenarios=("scenario1", "scenario2", "scenario3"),
    methods=_methods(
        "symbolic/bayes", "symbolic/bayes+sp", "non_symbolic/dynamic", "ground_truth/egreedy"
    ),
    reference="ground_truth/egreedy",
    claims=(
        Claim("scenario1", "symbolic/bayes", "≈ ground truth ε-greedy", 0.85, 1.0),
        Claim("scenario2", "symbolic/bayes", "≈ ground truth ε-greedy", 0.8, 1.0),
        Claim(
            "scenario3",
            "symbolic/bayes",
            "above ground truth, near non-symbolic (≈ 0.535)",
            0.45,
            0.7,
        ),
    ),
    note=(
        "Thesis 6.2.1: in scenarios 1 and 2 the Bayesian approach performs like ε-greedy "
        "on ground truth; in scenario 3 it is better than ground truth, close to the "
        "non-symbolic method. Symbols come from the ground truth of each situation. "
        "Equations 6.4-6.8 as written give `alternative_route`, which succeeds with "
        "p = 0.5 anywhere (SPEC 2), no evidence from any symbol: the clamp of 6.8 "
        "scores it 0 like the solutions that always fail, so states whose best solution "
        "it is (the box of scenario 1) are learned badly; see docs/symbolic.md."
    ),
)

FIG_6_3 = FigureSpec(
    key="fig6.3",
    title="Figure 6.3: dynamic representations",
    scenarios=("custom", "scenario3"),
    methods=_methods(
        "symbolic/dynamic",
        "symbolic/dynamic+sp",
        "symbolic/bayes",
        "non_symbolic/dynamic",
        "ground_truth/egreedy",
    ),
    reference="symbolic/dynamic",
    claims=(
        Claim("custom", "symbolic/dynamic", "0.985 (table 8.1, with perception)", 0.95),
        Claim("custom", "symbolic/dynamic+sp", "0.985 (table 8.1)", 0.95),
        Claim("scenario3", "symbolic/dynamic+sp", "0.54 (table 8.1)", 0.5),
        Claim("custom", "ground_truth/egreedy", "0.795 (table 8.1)", 0.7, 0.9),
        Claim("custom", "non_symbolic/dynamic", "0.74 (table 8.1)", 0.6, 0.9),
        Claim("scenario3", "symbolic/dynamic", "0.54 (table 8.1, with perception)", 0.5),
    ),
    note=(
        "Thesis 6.3.4: the eight representations (original, four ontology "
        "generalisations, the blocking-position formula and the two colour formulas), "
        "selected per decision by equation 6.9, find that colour alone decides the "
        "custom scenario and that only the blocking concept matters in scenario 3. "
        "Symbols come from the ground truth of each situation."
    ),
)

ORACLE_METHOD = "oracle/ie"
"""The yardstick of every learner: the ground-truth recoverer with interval estimation
told each failure's decisive state (the scenario file's ``decisive``)."""

SCENE_RULE_METHODS: tuple[Method, ...] = _methods(
    ORACLE_METHOD,
    "ground_truth/egreedy",
    "non_symbolic/dynamic",
    "symbolic/bayes",
    "symbolic/bayes+sp",
    "symbolic/dynamic",
    "symbolic/dynamic+sp",
    "symbolic/calibrated",
    "symbolic/calibrated+sp",
)
"""Every recoverer, as the scenarios decided by rules over the scene compare them: a new
recoverer joins the figure with one line here."""

SCENE_RULES = FigureSpec(
    key="scene-rules",
    title="Scenarios decided by the location and by the distance",
    scenarios=("location", "distance"),
    methods=SCENE_RULE_METHODS,
    reference=ORACLE_METHOD,
    claims=(
        Claim("location", ORACLE_METHOD, "learnable (not in the thesis): above 0.75", 0.75),
        Claim("distance", ORACLE_METHOD, "learnable (not in the thesis): above 0.75", 0.75),
    ),
    shows_learned_rules=True,
    note=(
        "Scenario files whose best solution is a list of rules over the scene "
        "(`rs_exp/scenarios/location.yaml`, `distance.yaml`): where nothing blocks the "
        "entrance, what stands in the middle decides (a person there is asked, one on the "
        "side ignored), or whether a ball is nearby (pushed) or distant (ignored). The "
        "ground-truth recoverer is told the full scene (`state: full_scene`, as in scenario "
        "3), the oracle the concepts the file's `decisive` formula selects (13 and 18 "
        "states). Below the tables: what `symbolic/dynamic` learned of each rule in one "
        "run, in its own words."
    ),
)

FIG_CALIBRATED = FigureSpec(
    key="symbolic-calibrated",
    title="The calibrated symbolic learner beside equations 6.1-6.9",
    scenarios=("scenario1", "scenario2", "scenario3", "custom"),
    methods=_methods(
        "symbolic/calibrated+sp",
        "symbolic/calibrated",
        "symbolic/dynamic+sp",
        "symbolic/bayes+sp",
    ),
    reference="symbolic/dynamic+sp",
    note=(
        "Not in the thesis: the symbolic learner with Beta evidence per representation "
        "cell and solution (the safe `alternative_route` keeps its success rate, "
        "failures count), the representation of lowest running log-loss instead of the "
        "largest posterior of 6.9, and exploration by the posterior's upper quantile "
        "after two tries of each solution in a cell; the representations of 6.3.4, the "
        "types alone, and what stands in the middle and the ball (figure scene-rules). "
        "`+sp`: symbols from symbol perception; see docs/symbolic.md."
    ),
)

ORACLE = FigureSpec(
    key="oracle",
    title="The oracle: ground truth told the decisive state",
    scenarios=(
        "incremental",
        "scenario1",
        "scenario2",
        "scenario3",
        "custom",
        *SCENE_RULES.scenarios,
    ),
    methods=_methods(ORACLE_METHOD, "ground_truth/ie", "ground_truth/egreedy"),
    reference=ORACLE_METHOD,
    note=(
        "The oracle is the ground-truth recoverer with interval estimation (4.4) told the "
        "state that decides each failure's best solution, the scenario file's `decisive` "
        "labelling: the blocking type in scenario 1 and the incremental scenario, its type "
        "and colour in scenarios 2 and 3, its colour in the custom scenario; in the "
        "scenarios decided by rules over the scene, their `state`. No robot can know it; "
        "it is what a learner of the four solutions can reach at best in these attempts, "
        "and the section *Share of the oracle* measures every learner against it. Where "
        "the scenario's own state is the decisive one, the oracle is `ground_truth/ie`; in "
        "scenario 3 the full-scene states of ground truth are many more than the 13 that "
        "decide."
    ),
)

DISCOVERY_METHOD = "non_symbolic/discovery"
"""The non-symbolic recoverer beyond the thesis: heading-invariant features, discovered
states (docs/non_symbolic.md)."""

VIEWS_METHOD = "non_symbolic/views"
"""The tuned non-symbolic recoverer: discovered states in views of what is near and of what
stands in front of the doorway (docs/non_symbolic.md)."""

DISCOVERY = FigureSpec(
    key="discovery",
    title="Non-symbolic recovery with discovered states and views, beside the faithful one "
    "and the oracle",
    scenarios=("incremental", "scenario1", "scenario2", "scenario3"),
    methods=_methods(
        VIEWS_METHOD,
        DISCOVERY_METHOD,
        "non_symbolic/dynamic",
        "ground_truth/egreedy",
        ORACLE_METHOD,
    ),
    reference=VIEWS_METHOD,
    note=(
        "`non_symbolic/discovery` sees what `non_symbolic/dynamic` sees, the recorded "
        "snapshots alone, but describes each by a heading-invariant hue x depth histogram "
        "of what is nearer than 3 m (40 values) and learns per failure state it discovers "
        "itself: a snapshot joins the state of its nearest remembered snapshot within a "
        "radius, or opens a new one, and each state keeps the action values of chapter 4 "
        "(ε-greedy, 0.02). `non_symbolic/views`, the tuned recoverer, adds the same "
        "histogram of only what stands in front of the doorway (the opening found in the "
        "depth image, each near pixel's offset along the wall from its centre; 80 values in "
        "all), discovers states in two views, the colours of the whole snapshot and the "
        "colours nearer than 2.25 m in front of the doorway, and decides by the view of the "
        "least predictive log-loss; a young state there tries its kin's best solution "
        "first (its state in the other view, else the state it was opened beside) and takes "
        "the kin's record once their bests agree. Figures 5.3 and 5.4 keep the faithful "
        "recoverer; the "
        "design, its ablation and how far it stands from the oracle are in "
        "docs/non_symbolic.md. Features: `rosrun rs_exp situation_features --features "
        "hue_depth` and `--features hue_depth_doorway`."
    ),
)

EVERY_LEARNER = FigureSpec(
    key="every-learner",
    title="Every learner on every scenario, beside the oracle",
    scenarios=ORACLE.scenarios,
    methods=_methods(
        ORACLE_METHOD,
        "ground_truth/egreedy",
        "non_symbolic/dynamic",
        "non_symbolic/discovery",
        "non_symbolic/views",
        "symbolic/bayes+sp",
        "symbolic/dynamic+sp",
        "symbolic/calibrated+sp",
    ),
    reference=ORACLE_METHOD,
    note=(
        "The faithful recoverers of chapters 4-6 and the ones built beside them, each on "
        "every scenario with the same seed (so a curve shown in another figure is the "
        "same here), against the oracle; the symbolic ones with perceived symbols. It "
        "fills the table *Share of the oracle*."
    ),
)

FIGURES: tuple[FigureSpec, ...] = (
    FIG_4_1,
    NAIVE_LEARNING,
    FIG_5_3,
    FIG_5_4,
    FIG_6_1,
    FIG_6_3,
    SCENE_RULES,
    FIG_CALIBRATED,
    ORACLE,
    DISCOVERY,
    EVERY_LEARNER,
)
"""Every figure ``reproduce`` knows, in report order."""

_FACING = "dataset=facing"
FIG_5_3_FACING = FigureSpec(
    key="fig5.3-facing",
    title="Figure 5.3, the robot facing the entrance",
    scenarios=("scenario1", "scenario3"),
    methods=_methods(f"non_symbolic/dynamic,{_FACING}", "ground_truth/egreedy"),
    reference="ground_truth/egreedy",
    claims=(
        Claim(
            "scenario1",
            f"non_symbolic/dynamic,{_FACING}",
            "below ground truth (clearly)",
            0.0,
            0.93,
        ),
        Claim(
            "scenario3",
            f"non_symbolic/dynamic,{_FACING}",
            "0.535 (table 8.1), above ground truth",
            0.385,
            1.0,
        ),
    ),
    note=(
        "Figure 5.3 on `data/dataset_facing` (`generate_dataset --variant facing`): the "
        "same scenes as the dataset, the robot at the same positions but facing the "
        "entrance (no heading noise), which the thesis's \"the robot looks at the "
        'entrance" (3.8) may also mean. It tests whether the heading noise is what keeps '
        "the histograms from telling the states apart; see docs/non_symbolic.md."
    ),
)

FIG_5_4_FACING = FigureSpec(
    key="fig5.4-facing",
    title="Figure 5.4, the robot facing the entrance",
    scenarios=("incremental",),
    methods=_methods(*(f"non_symbolic/{k},{_FACING}" for k in ("dynamic", "k10", "k50", "kN"))),
    reference=f"non_symbolic/dynamic,{_FACING}",
    claims=(Claim("incremental", f"non_symbolic/dynamic,{_FACING}", "≈ 0.9, best of all", 0.7),),
    note=(
        "Figure 5.4 on `data/dataset_facing`. Without heading noise the nearest snapshot "
        "finds the blocking type far more often than on the dataset, but the three "
        "entrances and the walls' depth histograms still separate the states less than "
        "appendix A needs: dynamic k gains little and stays level with k = 10 "
        "(docs/non_symbolic.md, measured)."
    ),
)

VARIANT_FIGURES: tuple[FigureSpec, ...] = (FIG_5_3_FACING, FIG_5_4_FACING)
"""Figures on dataset variants (``FigureSpec.dataset_variants``), not in :data:`FIGURES`:
the variant's dataset and features must be made first."""


def figure(key: str) -> FigureSpec:
    """The figure called ``key`` (of :data:`FIGURES` or :data:`VARIANT_FIGURES`)."""
    known = FIGURES + VARIANT_FIGURES
    for spec in known:
        if spec.key == key:
            return spec
    raise ValueError(f"unknown figure {key!r} (known: {', '.join(f.key for f in known)})")
