"""The symbolic recoverer of thesis chapter 6, free of ROS.

Scenes are concepts (:mod:`.concepts`) read from observation strings, mappings or
sentences (:mod:`.sentence`); representations (:mod:`.representations`) built from the
ontology (:mod:`.ontology`) and formulas (:mod:`.formulas`) turn them into symbols; the
Bayesian approach of equations 6.1-6.9 (:mod:`.bayes`) picks the solution.
"""
