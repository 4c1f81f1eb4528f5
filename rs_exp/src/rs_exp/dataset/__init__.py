"""The dataset of thesis 3.8 and 7.1 (SPEC 8, 9): 2340 failure situations and 720 training
samples, rendered by `rs_exp.sim`. docs/dataset.md describes it."""
