# Ground-truth recoverer (thesis chapter 4); the defaults of GroundTruthConfig.
# Keys are the same as the ROS parameters of the brain node (dotted: exploration.epsilon).
exploration:
  scheme: egreedy      # naive | egreedy | ie; thesis 4.6 uses epsilon-greedy
  epsilon: 0.05        # egreedy: probability of a random choice
  n: 25                # naive: random training attempts per run
  keep_learning: true # naive: update the means while exploiting (false: freeze after training)
  alpha: 0.05          # ie: upper bound of the 100(1 - alpha)% interval
  quantile: t          # ie: t (Student) or z (normal, 1.96)
