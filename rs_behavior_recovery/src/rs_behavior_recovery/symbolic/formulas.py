"""Formulas in a small first-order logic over the concepts of a scene (thesis 6.3.2).

Grammar (Unicode or ASCII; docs/symbolic.md has examples)::

    formula    = conjunction { ("∨" | "or" | "|") conjunction }
    conjunction= unary { ("∧" | "and" | "&") unary }
    unary      = ("¬" | "not" | "~" | "!") unary
               | ("∃" | "exists" | "∀" | "forall") variable ["."] formula
               | predicate "(" variable ")"
               | "(" formula ")"

A quantifier reaches as far to the right as it can (write parentheses to stop it). The
predicates are the ontology's names (``Box``, ``Object``, ``Blue``, ``Side``, ...; case
does not matter): ``P(x)`` holds when the concept bound to ``x`` is, or has, a ``P``.
Variables range over the concepts of one scene; ``∃`` over no concepts is false.
"""

from __future__ import annotations

import dataclasses
import os
import re
from collections.abc import Mapping, Sequence
from pathlib import Path

from rs_behavior_recovery.symbolic.errors import FormulaError
from rs_behavior_recovery.symbolic.files import CONFIG_DIR
from rs_util.concepts import Concept, Facet, subject
from rs_util.input_files import InputFileError, load_yaml
from rs_util.ontology import Ontology

_TOKEN = re.compile(r"\s*(?:(?P<ident>[A-Za-z_][A-Za-z_0-9]*)|(?P<sym>[∃∀∧∨¬()&|~!.]))")
_KEYWORDS = {
    "exists": "∃",
    "forall": "∀",
    "and": "∧",
    "or": "∨",
    "not": "¬",
    "&": "∧",
    "|": "∨",
    "~": "¬",
    "!": "¬",
}
MAX_FORMULA_DEPTH = 100
"""Deepest nesting of negations, quantifiers and parentheses a formula may have (ours nest
at most 4 deep): the parser, evaluation and description recurse once per level, so a
formula nested thousands deep is refused with its position instead of exhausting Python's
recursion."""
MAX_QUANTIFIERS = 6
"""Most quantifiers inside each other (ours: 1): evaluation visits every assignment of the
scene's concepts to their variables, ``n**k`` for ``k`` of them, so more would not end."""


# -- the syntax tree ------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class Predicate:
    word: str
    variable: str


@dataclasses.dataclass(frozen=True)
class Not:
    operand: Node


@dataclasses.dataclass(frozen=True)
class And:
    operands: tuple[Node, ...]


@dataclasses.dataclass(frozen=True)
class Or:
    operands: tuple[Node, ...]


@dataclasses.dataclass(frozen=True)
class Exists:
    variable: str
    body: Node


@dataclasses.dataclass(frozen=True)
class ForAll:
    variable: str
    body: Node


Node = Predicate | Not | And | Or | Exists | ForAll


# -- formulas -------------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class Formula:
    """A parsed formula: its text, its tree, and the ontology its predicates refer to."""

    text: str
    root: Node
    ontology: Ontology = dataclasses.field(repr=False, compare=False)

    def holds(self, concepts: Sequence[Concept]) -> bool:
        """Truth of the (closed) formula over the concepts of one scene."""
        return _evaluate(self.root, [_isa(c, self.ontology) for c in concepts], {})

    def satisfied_by(self, concept: Concept) -> bool:
        """Whether one concept satisfies the condition of ``∃x φ(x)``: ``φ(concept)``."""
        variable, body = self.condition()
        return _evaluate(body, [], {variable: _isa(concept, self.ontology)})

    def condition(self) -> tuple[str, Node]:
        """The variable and body of ``∃x φ(x)``, which a selection of concepts uses."""
        if isinstance(self.root, Exists):
            return self.root.variable, self.root.body
        raise FormulaError(f"'{self.text}' selects no concepts: it needs the form ∃x φ(x)")


def parse_formula(text: str, ontology: Ontology) -> Formula:
    """Parse ``text``; :class:`FormulaError` names the position of what is wrong."""
    return Formula(text, _Parser(text, ontology).parse(), ontology)


def load_formulas(path: str | os.PathLike | None, ontology: Ontology) -> dict[str, Formula]:
    """The named formulas of a data file (default ``config/formulas.yaml``): name: text."""
    path = Path(path) if path is not None else CONFIG_DIR / "formulas.yaml"
    try:
        data = load_yaml(path) or {}
    except InputFileError as error:
        raise FormulaError(str(error)) from None
    if not isinstance(data, Mapping):
        raise FormulaError(f"{path}: expected a mapping of names to formulas")
    formulas = {}
    for name, text in data.items():
        try:
            formulas[str(name)] = parse_formula(str(text), ontology)
        except FormulaError as error:
            raise FormulaError(f"{path}: formula '{name}': {error}") from None
    return formulas


# -- English, for explanations --------------------------------------------------------------
def describe(formula: Formula, holds: bool = True) -> str:
    """The formula in words: ``something is blue or green`` (``nothing is ...`` if not)."""
    root = formula.root
    if isinstance(root, Exists):
        return ("something is " if holds else "nothing is ") + _words(root.body, formula.ontology)
    if isinstance(root, Not) and isinstance(root.operand, Exists):
        return describe(Formula(formula.text, root.operand, formula.ontology), not holds)
    return f"{formula.text} holds" if holds else f"{formula.text} does not hold"


def _words(node: Node, ontology: Ontology) -> str:
    if isinstance(node, Predicate):
        if ontology.facet(node.word) is Facet.TYPE:
            return subject(node.word)
        return ontology.phrase(node.word)
    if isinstance(node, Not):
        return "not " + _words(node.operand, ontology)
    if isinstance(node, (And, Or)):
        glue = " and " if isinstance(node, And) else " or "
        return glue.join(_words(operand, ontology) for operand in node.operands)
    return "such that " + _words(node.body, ontology)


# -- evaluation -----------------------------------------------------------------------------
def _isa(concept: Concept, ontology: Ontology) -> frozenset[str]:
    return frozenset(a for word in concept.words().values() for a in ontology.ancestors(word))


def _evaluate(node: Node, scene: list[frozenset[str]], env: dict[str, frozenset[str]]) -> bool:
    if isinstance(node, Predicate):
        return node.word in env[node.variable]
    if isinstance(node, Not):
        return not _evaluate(node.operand, scene, env)
    if isinstance(node, And):
        return all(_evaluate(operand, scene, env) for operand in node.operands)
    if isinstance(node, Or):
        return any(_evaluate(operand, scene, env) for operand in node.operands)
    test = any if isinstance(node, Exists) else all
    return test(_evaluate(node.body, scene, {**env, node.variable: c}) for c in scene)


# -- parsing --------------------------------------------------------------------------------
class _Parser:
    """Recursive descent over the grammar of the module docstring."""

    def __init__(self, text: str, ontology: Ontology) -> None:
        self.text = text
        self.ontology = ontology
        self.tokens: list[tuple[str, int]] = []
        position = 0
        while position < len(text):
            match = _TOKEN.match(text, position)
            if match is None:
                if text[position:].strip() == "":
                    break
                offset = position + len(text[position:]) - len(text[position:].lstrip())
                raise FormulaError(f"unexpected character '{text[offset]}'", text, offset)
            token = match.group("ident") or match.group("sym")
            start = match.start("ident") if match.group("ident") else match.start("sym")
            self.tokens.append((_KEYWORDS.get(token.lower(), token), start))
            position = match.end()
        self.i = 0
        self.depth = 0
        self.bound: list[str] = []

    def parse(self) -> Node:
        if not self.tokens:
            raise FormulaError("the formula is empty", self.text, 0)
        node = self._disjunction()
        if self.i < len(self.tokens):
            token, position = self.tokens[self.i]
            raise FormulaError(
                f"unexpected '{token}' after a complete formula", self.text, position
            )
        return node

    def _disjunction(self) -> Node:
        operands = [self._conjunction()]
        while self._accept("∨"):
            operands.append(self._conjunction())
        return operands[0] if len(operands) == 1 else Or(tuple(operands))

    def _conjunction(self) -> Node:
        operands = [self._unary()]
        while self._accept("∧"):
            operands.append(self._unary())
        return operands[0] if len(operands) == 1 else And(tuple(operands))

    def _unary(self) -> Node:
        self.depth += 1
        try:
            return self._nested()
        finally:
            self.depth -= 1

    def _nested(self) -> Node:
        token, position = self._next("a formula")
        if self.depth > MAX_FORMULA_DEPTH and token in ("¬", "∃", "∀", "("):
            raise FormulaError(
                f"nested more than {MAX_FORMULA_DEPTH} deep (MAX_FORMULA_DEPTH)",
                self.text,
                position,
            )
        if token == "¬":
            return Not(self._unary())
        if token in ("∃", "∀"):
            if len(self.bound) >= MAX_QUANTIFIERS:
                raise FormulaError(
                    f"more than {MAX_QUANTIFIERS} quantifiers inside each other (MAX_QUANTIFIERS)",
                    self.text,
                    position,
                )
            variable = self._variable()
            self._accept(".")
            self.bound.append(variable)
            body = self._disjunction()
            self.bound.pop()
            return Exists(variable, body) if token == "∃" else ForAll(variable, body)
        if token == "(":
            node = self._disjunction()
            self._expect(")", f"to close the '(' at position {position}")
            return node
        if not token[0].isalpha() or token in _KEYWORDS.values():
            raise FormulaError(
                f"expected a predicate, '(', '¬' or a quantifier, found '{token}'",
                self.text,
                position,
            )
        word = self.ontology.predicate(token)
        if word is None:
            known = ", ".join(node.name for node in self.ontology.nodes.values())
            raise FormulaError(f"unknown predicate '{token}' (known: {known})", self.text, position)
        self._expect("(", f"after the predicate '{token}'")
        variable_position = self._position()
        variable = self._variable()
        if variable not in self.bound:
            raise FormulaError(
                f"the variable '{variable}' is not bound by a quantifier "
                "(write ∃x or exists x before it)",
                self.text,
                variable_position,
            )
        self._expect(")", f"to close the argument of '{token}'")
        return Predicate(word, variable)

    def _variable(self) -> str:
        token, position = self._next("a variable")
        if (
            not token[0].isalpha()
            or token in _KEYWORDS.values()
            or self.ontology.predicate(token) is not None
        ):
            raise FormulaError(f"expected a variable, found '{token}'", self.text, position)
        return token

    def _accept(self, token: str) -> bool:
        if self.i < len(self.tokens) and self.tokens[self.i][0] == token:
            self.i += 1
            return True
        return False

    def _expect(self, token: str, why: str) -> None:
        if not self._accept(token):
            found = f"'{self.tokens[self.i][0]}'" if self.i < len(self.tokens) else "the end"
            raise FormulaError(
                f"expected '{token}' {why}, found {found}", self.text, self._position()
            )

    def _next(self, expected: str) -> tuple[str, int]:
        if self.i >= len(self.tokens):
            raise FormulaError(
                f"the formula ends where {expected} should come", self.text, len(self.text)
            )
        self.i += 1
        return self.tokens[self.i - 1]

    def _position(self) -> int:
        return self.tokens[self.i][1] if self.i < len(self.tokens) else len(self.text)
