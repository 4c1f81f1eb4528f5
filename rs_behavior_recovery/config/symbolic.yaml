# The symbolic recoverer (thesis chapter 6): the defaults of
# rs_behavior_recovery.symbolic.config.SymbolicConfig. Relative paths are read from this
# folder. The same keys work as ROS parameters (~symbolic/epsilon, ...) and as the
# config mapping of rs_behavior_recovery.registry.create("symbolic", config).
epsilon: 0.0                  # epsilon-greedy on top of 6.9; 0 = off (SPEC 7)
ontology: ontology.yaml       # concept and property trees, sentence forms
formulas: formulas.yaml       # named formulas in first-order logic
representations: representations.yaml
use: []                       # representations to use; [] = all; [original] = plain 6.2
learner: naive_bayes          # naive_bayes (equations 6.1-6.9), calibrated or induced (docs/symbolic.md)
# The calibrated learner (preset symbolic/calibrated: learner calibrated, representations
# representations_calibrated.yaml):
prior_strength: 0.5           # weight, in tries, of a solution's overall success rate in a cell
explore_by: upper_bound       # upper_bound | thompson | mean, once each solution had min_tries
upper_quantile: 0.75          # the quantile of the Beta posterior for upper_bound
min_tries: 2                  # tries of every solution in a cell before the posterior decides
# The induced learner (preset symbolic/induced: learner induced, prior_strength 1.0) lists
# no representations; it reads the ontology alone:
split_cost: 3.0               # log marginal-likelihood gain (nats) a split of a leaf must exceed
leaf_strength: 2.0            # weight, in tries, of a leaf's success rate as a scene's prior
max_depth: 4                  # depth of its trees
refit_every: 4                # attempts between regrowing the trees (x2, x4, then 1/16 of all)
level_facets: 0               # 0: the tree alone; 1-4: averaged with the ontology's leaf-level
                              # partitions of up to that many facets (preset induced_averaged: 2)
cell_cost: 3.0                # nats such a partition pays per cell beyond one (preset: 0)
sample_model: false           # each choice draws one model by its weight (preset: true)
