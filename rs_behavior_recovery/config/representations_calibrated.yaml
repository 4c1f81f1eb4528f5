# The representations r(O) the symbolic recoverer weighs against each other (thesis
# 6.3.4, equation 6.9). Kinds: original | ontology (concept_depth, property_depth: the
# depth in the ontology trees of config/ontology.yaml each word is cut to, root = 0) |
# selection (formula: the concepts c with phi(c) for a formula exists x phi(x)) |
# label (formula: one symbol, the formula's name or not_<name>). A formula is a name in
# config/formulas.yaml or a formula's text.
# The calibrated learner (learner: calibrated) weighs these: the eight of 6.3.4, the
# things alone, which fit scenario 1, and what stands in the middle and the ball, which fit
# scenarios where the location or the distance decides. Its choice of representation by log-loss does not
# use a representation that predicts worse, so one can join at the price of a few
# attempts spent finding out (docs/symbolic.md).
representations:
  - {name: original, kind: original}
  # Concept level: 0 = Thing, 1 = Object or Person. Property level: 1 = Left and Right
  # become Side, 2 = the words as observed (colours and distances have no depth 2).
  - {name: thing, kind: ontology, concept_depth: 0, property_depth: 2}
  - {name: thing_side, kind: ontology, concept_depth: 0, property_depth: 1}
  - {name: object, kind: ontology, concept_depth: 1, property_depth: 2}
  - {name: object_side, kind: ontology, concept_depth: 1, property_depth: 1}
  - {name: nearby_middle, kind: selection, formula: nearby_middle}
  - {name: blue_or_green, kind: label, formula: blue_or_green}
  - {name: red_or_yellow, kind: label, formula: red_or_yellow}
  # The things alone: every property cut to depth 0 (box, ball, person, nothing).
  - {name: type_only, kind: ontology, concept_depth: 2, property_depth: 0}
  # What stands in the middle, and the ball: where the location or the distance decides.
  - {name: middle, kind: selection, formula: ∃x Middle(x)}
  - {name: ball, kind: selection, formula: ∃x Ball(x)}
