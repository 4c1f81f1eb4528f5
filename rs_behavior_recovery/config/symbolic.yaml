# The symbolic recoverer (thesis chapter 6): the defaults of
# rs_behavior_recovery.symbolic.config.SymbolicConfig. Relative paths are read from this
# folder. The same keys work as ROS parameters (~symbolic/epsilon, ...) and as the
# config mapping of rs_behavior_recovery.registry.create("symbolic", config).
epsilon: 0.0                  # epsilon-greedy on top of 6.9; 0 = off (SPEC 7)
ontology: ontology.yaml       # concept and property trees, sentence forms
formulas: formulas.yaml       # named formulas in first-order logic
representations: representations.yaml
use: []                       # representations to use; [] = all; [original] = plain 6.2
