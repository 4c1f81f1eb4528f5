"""Settings of the symbolic recoverer (``config/symbolic.yaml`` holds the same defaults)."""

from __future__ import annotations

import dataclasses
import enum
import os
from collections.abc import Mapping
from pathlib import Path

from rs_behavior_recovery.symbolic.calibrated import ExploreBy
from rs_behavior_recovery.symbolic.errors import FormulaError, RepresentationError
from rs_behavior_recovery.symbolic.files import CONFIG_DIR
from rs_behavior_recovery.symbolic.formulas import load_formulas
from rs_behavior_recovery.symbolic.representations import Representation, load_representations
from rs_util.ontology import Ontology, OntologyError


class SymbolicLearner(enum.Enum):
    """Which learner reads the representations."""

    NAIVE_BAYES = "naive_bayes"
    """Equations 6.1-6.9 as the thesis writes them (the reproduction of chapter 6)."""
    CALIBRATED = "calibrated"
    """Beta evidence per representation cell, the representation of lowest log-loss,
    exploration by posterior uncertainty (:mod:`.calibrated`)."""
    INDUCED = "induced"
    """No listed representations: a tree over tests generated from the ontology, grown on
    marginal likelihood, Thompson sampling in its leaves (:mod:`.induced`)."""


@dataclasses.dataclass(frozen=True)
class SymbolicConfig:
    """The data files and options; a relative path is read from the package's ``config``."""

    learner: SymbolicLearner = SymbolicLearner.NAIVE_BAYES
    """The thesis's naive Bayes over representations, or the calibrated learner."""
    epsilon: float = 0.0
    """Epsilon-greedy on top of the Bayesian choice; 0 = off, the thesis setting (SPEC 7)."""
    ontology: str = "ontology.yaml"
    formulas: str = "formulas.yaml"
    representations: str = "representations.yaml"
    use: tuple[str, ...] = ()
    """Names of the representations to use, in this order; empty = all of the file.
    ``[original]`` is the plain Bayesian approach of 6.2."""
    prior_strength: float = 0.5
    """Calibrated learner: weight (in tries) of a solution's overall success rate as the
    prior of its success rate in a representation cell."""
    explore_by: ExploreBy = ExploreBy.UPPER_BOUND
    """Calibrated learner: an upper quantile of the posterior (upper_bound), a sample of
    it (thompson) or its mean (mean), once every solution had ``min_tries`` in the cell."""
    upper_quantile: float = 0.75
    """Calibrated learner: the quantile of ``explore_by: upper_bound``."""
    min_tries: int = 2
    """Calibrated learner: tries of each solution in a cell before the posterior decides."""
    split_cost: float = 3.0
    """Induced learner: log marginal-likelihood gain (nats) a split must exceed."""
    leaf_strength: float = 2.0
    """Induced learner: weight (in tries) of a leaf's success rate as the prior of a scene's."""
    max_depth: int = 4
    """Induced learner: depth of its trees."""
    refit_every: int = 4
    """Induced learner: attempts between regrowing the trees (twice, then four times as
    many later on)."""
    level_facets: int = 0
    """Induced learner: 0, the tree alone; 1 or 2, the tree averaged with the partitions by
    the ontology's leaf level of every set of that many facets or fewer (by type; by type
    and colour; ...), each weighed by its marginal likelihood."""
    cell_cost: float = 3.0
    """Induced learner with ``level_facets``: nats a partition pays per cell beyond one."""
    sample_model: bool = False
    """Induced learner with ``level_facets``: each choice draws one model by its weight
    (False: the weighted mean of the models' rates)."""

    def __post_init__(self) -> None:
        if not 0.0 <= self.epsilon <= 1.0:
            raise ValueError(f"epsilon must lie in [0, 1], got {self.epsilon}")
        if not self.prior_strength > 0.0:
            raise ValueError(f"prior_strength must be positive, got {self.prior_strength}")
        if not 0.5 <= self.upper_quantile < 1.0:
            raise ValueError(f"upper_quantile must lie in [0.5, 1), got {self.upper_quantile}")
        if self.min_tries < 0:
            raise ValueError(f"min_tries cannot be negative, got {self.min_tries}")
        if not self.leaf_strength > 0.0:
            raise ValueError(f"leaf_strength must be positive, got {self.leaf_strength}")
        if self.max_depth < 0 or self.refit_every < 1:
            raise ValueError("max_depth must be >= 0 and refit_every >= 1")
        if not 0 <= self.level_facets <= 4:
            raise ValueError(f"level_facets must lie in 0..4, got {self.level_facets}")
        if self.learner is not SymbolicLearner.NAIVE_BAYES and self.epsilon > 0.0:
            raise ValueError(
                "epsilon is for learner naive_bayes; "
                "the calibrated learner explores by its posterior"
            )
        object.__setattr__(self, "use", tuple(str(name) for name in self.use))


def load_symbolic_config(source: Mapping | str | os.PathLike | None = None) -> SymbolicConfig:
    """Defaults overridden by a mapping (nested or dotted keys) or a YAML file."""
    from rs_util.config import load_config

    return load_config(SymbolicConfig, source)


def build(config: SymbolicConfig) -> tuple[Ontology, list[Representation]]:
    """The ontology and the representations a config names."""
    ontology = Ontology.from_file(_resolve(config.ontology, "ontology", OntologyError))
    formulas = load_formulas(_resolve(config.formulas, "formulas", FormulaError), ontology)
    representations = load_representations(
        _resolve(config.representations, "representations", RepresentationError),
        ontology,
        formulas,
    )
    if config.use:
        by_name = {r.name: r for r in representations}
        missing = [name for name in config.use if name not in by_name]
        if missing:
            raise RepresentationError(
                f"'use' names unknown representations {missing}; known: {sorted(by_name)}"
            )
        representations = [by_name[name] for name in config.use]
    return ontology, representations


def _resolve(name: str, key: str, error: type[ValueError]) -> Path:
    """The data file a setting names; ``error`` names the setting if there is no such file."""
    path = Path(os.path.expanduser(name))
    path = path if path.is_absolute() else CONFIG_DIR / path
    if "\0" in name or not path.is_file():
        raise error(
            f"'{key}': no such file {str(path)!r} (a relative path is read from {CONFIG_DIR})"
        )
    return path


PRESETS: dict[str, dict] = {
    "dynamic": {},
    "bayes": {"use": ["original"]},
    "calibrated": {
        "learner": SymbolicLearner.CALIBRATED.value,
        "representations": "representations_calibrated.yaml",
    },
    "induced": {"learner": SymbolicLearner.INDUCED.value, "prior_strength": 1.0},
    "induced_averaged": {
        "learner": SymbolicLearner.INDUCED.value,
        "prior_strength": 1.0,
        "level_facets": 2,
        "cell_cost": 0.0,
        "sample_model": True,
    },
}
"""Named presets of a method (``symbolic/dynamic``, ``symbolic/bayes``; :mod:`.plugin`): all
representations of 6.3.4 (equation 6.9), or the original one alone (6.2); or all
representations read by the calibrated learner (``symbolic/calibrated``); or none listed, the
tests the induced learner makes of the ontology (``symbolic/induced``), or those averaged
with the ontology's leaf-level partitions (``symbolic/induced_averaged``)."""
