"""Candidate tests of the induced learner, generated from the ontology alone (thesis 6.3).

A test is a formula ∃x(P_type(x) ∧ P_colour(x) ∧ P_location(x) ∧ P_distance(x)) of the
formula language over one variable, each ``P`` a word of its facet's ontology tree: a leaf
(``Red``), an inner node, which generalises its leaves (``Side``: ``Left`` or ``Right``;
``Object``: ``Box`` or ``Ball``), a group of two or more, but not all, children of an
inner node (``Red`` or ``Yellow``: the Warm/Cold-style groups a tree does not name), or no
condition at all (the tree's root). Nothing of a scenario is written here: a new word or
group in the ontology file is a new candidate the next time the tests are made.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Sequence

import numpy as np

from rs_util.concepts import Concept, Facet
from rs_util.ontology import Ontology

MAX_GROUP_CHILDREN = 6
"""Inner nodes with more children than this contribute only themselves, no groups: the
number of groups grows as 2^children."""


@dataclasses.dataclass(frozen=True)
class WordSet:
    """One predicate of a facet: the leaves it admits and how it is said."""

    facet: Facet
    leaves: frozenset[str]
    name: str
    """``red``, ``side``, ``red or yellow``."""


@dataclasses.dataclass(frozen=True)
class CandidateTest:
    """∃x with one predicate per constrained facet (none constrained: something is there)."""

    predicates: tuple[WordSet, ...]

    def satisfied_by(self, concept: Concept) -> bool:
        for predicate in self.predicates:
            word = concept.word(predicate.facet)
            if word is None or word.value not in predicate.leaves:
                return False
        return True

    def holds(self, concepts: Sequence[Concept]) -> bool:
        return any(self.satisfied_by(concept) for concept in concepts)

    def describe(self) -> str:
        """``a red or yellow ball is on the side``; ``something is there``."""
        words = {p.facet: p.name for p in self.predicates}
        if not words:
            return "something is there"
        noun = words.get(Facet.TYPE, "thing")
        adjectives = [words[f] for f in (Facet.DISTANCE, Facet.COLOUR) if f in words]
        location = words.get(Facet.LOCATION)
        where = "" if location is None else f" {_location_phrase(location)}"
        article = "an" if (adjectives or [noun])[0][:1] in "aeiou" else "a"
        return f"{article} {' '.join([*adjectives, noun])} is there{where}"

    @property
    def size(self) -> int:
        return len(self.predicates)


def _location_phrase(name: str) -> str:
    if name == "middle":
        return "in the middle"
    return f"on the {name}"


def facet_predicates(ontology: Ontology, facet: Facet) -> list[WordSet]:
    """Every predicate of one facet's tree: its inner nodes below the root, its leaves and
    the groups of siblings (the root admits everything and is left out)."""
    nodes = [node for node in ontology.nodes.values() if node.facet is facet]
    children: dict[str, list[str]] = {}
    for node in nodes:
        if node.parent is not None:
            children.setdefault(node.parent, []).append(node.word)
    leaves_below: dict[str, frozenset[str]] = {}

    def below(word: str) -> frozenset[str]:
        if word not in leaves_below:
            kids = children.get(word, [])
            leaves_below[word] = (
                frozenset({word}) if not kids else frozenset().union(*map(below, kids))
            )
        return leaves_below[word]

    made: dict[frozenset[str], WordSet] = {}
    for node in sorted(nodes, key=lambda n: (n.depth, n.word)):
        leaves = below(node.word)
        if node.parent is not None and leaves not in made:
            made[leaves] = WordSet(facet, leaves, node.word)
    for node in sorted(nodes, key=lambda n: (n.depth, n.word)):
        kids = sorted(children.get(node.word, []))
        if not 3 <= len(kids) <= MAX_GROUP_CHILDREN:
            continue
        for size in range(2, len(kids)):
            for group in itertools.combinations(kids, size):
                leaves = frozenset().union(*map(below, group))
                if leaves not in made:
                    made[leaves] = WordSet(facet, leaves, " or ".join(group))
    root_leaves = frozenset().union(*(below(n.word) for n in nodes if n.parent is None))
    return [w for w in made.values() if w.leaves != root_leaves]


def candidate_tests(ontology: Ontology, max_predicates: int = 4) -> list[CandidateTest]:
    """Every test of at most ``max_predicates`` predicates, one per facet, fewest first."""
    per_facet = [facet_predicates(ontology, facet) for facet in Facet]
    tests = []
    for size in range(0, min(max_predicates, len(per_facet)) + 1):
        for facets in itertools.combinations(range(len(per_facet)), size):
            for predicates in itertools.product(*(per_facet[f] for f in facets)):
                tests.append(CandidateTest(tuple(predicates)))
    return tests


def holds_matrix(tests: Sequence[CandidateTest], scenes: Sequence[Sequence[Concept]]) -> np.ndarray:
    """``(S, C)`` bool: which test holds in which scene (each distinct concept judged once)."""
    by_concept: dict[Concept, np.ndarray] = {}
    matrix = np.zeros((len(scenes), len(tests)), dtype=bool)
    for s, concepts in enumerate(scenes):
        for concept in concepts:
            row = by_concept.get(concept)
            if row is None:
                row = np.array([test.satisfied_by(concept) for test in tests], dtype=bool)
                by_concept[concept] = row
            matrix[s] |= row
    return matrix


def level_partitions(tests: Sequence[CandidateTest], max_facets: int = 2) -> list[list[int]]:
    """Per set of at most ``max_facets`` facets, the tests that name one leaf of each: the
    scenes alike in all of them share a cell (by type: every type its own cell; by type and
    colour: every coloured type). The facets' ontology levels, as multiway partitions."""
    facets = list(Facet)
    partitions = []
    for size in range(1, max_facets + 1):
        for chosen in itertools.combinations(facets, size):
            members = [
                index
                for index, test in enumerate(tests)
                if tuple(p.facet for p in test.predicates) == chosen
                and all(len(p.leaves) == 1 for p in test.predicates)
            ]
            if members:
                partitions.append(members)
    return partitions
