"""The errors of the symbolic representation: each names what it could not read and where.

The ontology's and the sentences' own (`rs_util.ontology.OntologyError`,
`rs_util.sentence.SentenceError`) are the vocabulary's, read in rs_util.
"""

from __future__ import annotations


class SymbolicError(ValueError):
    """Base of the errors of the symbolic recoverer's own data files (formulas, representations)."""


class FormulaError(SymbolicError):
    """A formula does not parse, or uses a predicate or variable it may not.

    ``position`` is the character offset in the formula text, counted from 0.
    """

    def __init__(self, message: str, text: str = "", position: int | None = None) -> None:
        if position is not None and text:
            message = f"{message} at position {position}\n  {text}\n  {' ' * position}^"
        super().__init__(message)
        self.text = text
        self.position = position


class RepresentationError(SymbolicError):
    """A representation in the configuration is unknown or incompletely described."""
