# Interval Estimation's two settings at once: the confidence level (alpha) and the
# quantile of its upper bound (Student's t, the thesis's, or the normal z), in scenarios
# 1 and 3: a heatmap of the final mean per scenario (docs/sweeps.md).
#   rosrun rs_exp sweep rs_exp/sweeps/interval_estimation.yaml
name: interval_estimation
runs: 1000
seeds: [0]
scenarios: [scenario1, scenario3]
methods:
  - method: ground_truth/ie
    parameters:
      alpha: [0.01, 0.05, 0.1, 0.2]
      quantile: [t, z]
