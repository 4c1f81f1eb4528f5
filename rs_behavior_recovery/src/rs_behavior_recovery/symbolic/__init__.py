"""The symbolic recoverer of thesis chapter 6, free of ROS.

Scenes are the vocabulary's concepts (`rs_util.concepts`), read from observation strings,
mappings or sentences over the ontology (`rs_util.sentence`, `rs_util.ontology`, whose
default file is this package's ``config/ontology.yaml``: :mod:`.files`); representations
(:mod:`.representations`) built from the ontology and formulas (:mod:`.formulas`) turn them
into symbols; the Bayesian approach of equations 6.1-6.8 (:mod:`.bayes`) scores the
solutions and 6.9 (:mod:`.learner`) picks one. :class:`SymbolicRecoverer` is the live
robot's recoverer, :class:`SymbolicBatchLearner` the experiments' fast path.
docs/symbolic.md explains the choices.
"""

from rs_behavior_recovery.symbolic.config import SymbolicConfig, load_symbolic_config
from rs_behavior_recovery.symbolic.errors import (
    FormulaError,
    RepresentationError,
    SymbolicError,
)
from rs_behavior_recovery.symbolic.experiments import SymbolicBatchLearner
from rs_behavior_recovery.symbolic.formulas import Formula, parse_formula
from rs_behavior_recovery.symbolic.learner import SymbolicBatch
from rs_behavior_recovery.symbolic.recoverer import SymbolicRecoverer, create_symbolic
from rs_behavior_recovery.symbolic.representations import RepresentationKind, load_representations

__all__ = [
    "Formula",
    "FormulaError",
    "RepresentationError",
    "RepresentationKind",
    "SymbolicBatch",
    "SymbolicBatchLearner",
    "SymbolicConfig",
    "SymbolicError",
    "SymbolicRecoverer",
    "create_symbolic",
    "load_representations",
    "load_symbolic_config",
    "parse_formula",
]
