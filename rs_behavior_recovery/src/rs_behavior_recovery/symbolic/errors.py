"""The errors of the symbolic representation: each names what it could not read and where."""

from __future__ import annotations


class SymbolicError(ValueError):
    """Base of every error of the symbolic recoverer's inputs (data files, sentences)."""


class OntologyError(SymbolicError):
    """The ontology data file is malformed, or a word is not in the ontology."""


class SentenceError(SymbolicError):
    """A sentence does not follow the grammar of docs/symbolic.md.

    ``word`` is the offending word (``None`` at the end of the sentence) and ``index`` its
    position among the sentence's words, counted from 0.
    """

    def __init__(self, message: str, word: str | None = None, index: int | None = None) -> None:
        super().__init__(message)
        self.word = word
        self.index = index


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
