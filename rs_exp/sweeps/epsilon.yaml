# How much exploration does each recoverer want? The final mean (last 20 attempts) of
# four methods against their exploration parameter, in scenarios 1 and 2, two seeds each:
# 4 methods x 3 values x 2 scenarios x 2 seeds = 48 curves of 1000 runs (docs/sweeps.md).
#   rosrun rs_exp sweep rs_exp/sweeps/epsilon.yaml
name: epsilon
runs: 1000
seeds: [0, 1]
scenarios: [scenario1, scenario2]
parameters:
  epsilon: [0.02, 0.05, 0.1]
methods:
  - ground_truth/egreedy
  - symbolic/bayes
  - symbolic/dynamic
  # Naive exploration has no epsilon: its training window is swept instead.
  - method: ground_truth/naive25
    parameters:
      n: [10, 25, 100]
