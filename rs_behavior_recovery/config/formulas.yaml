# Named formulas in first-order logic over the concepts of a scene (thesis 6.3.2, 6.3.4).
# Unicode (∃ ∀ ∧ ∨ ¬) or ASCII (exists forall and or not); predicates are the names of
# config/ontology.yaml. Representations (config/representations.yaml) refer to them by name.
nearby_middle: ∃x(Nearby(x) ∧ Middle(x))
blue_or_green: ∃x(Blue(x) ∨ Green(x))
red_or_yellow: ∃x(Red(x) ∨ Yellow(x))
