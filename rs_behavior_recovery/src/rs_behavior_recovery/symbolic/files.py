"""The symbolic recoverer's data files, in rs_behavior_recovery's ``config/`` folder.

Found as every package's data files are (`rs_util.files.package_path`): in the source space,
or in ``share/rs_behavior_recovery`` of an install space. The ontology is read by the
vocabulary's own reader (`rs_util.ontology`); the formulas and representations by
:mod:`.formulas` and :mod:`.representations`.
"""

from __future__ import annotations

from rs_util.files import package_path

CONFIG_DIR = package_path("rs_behavior_recovery", "config")
"""Where the default data files live; a relative path of `SymbolicConfig` is read from it."""
ONTOLOGY_FILE = CONFIG_DIR / "ontology.yaml"
"""The concept and property trees over the vocabulary's words (thesis 6.3.1)."""
