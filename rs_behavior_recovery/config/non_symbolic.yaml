# The non-symbolic recoverer (thesis chapter 5, appendix A): the defaults of
# rs_behavior_recovery.non_symbolic.config.NonSymbolicConfig. The same keys work as ROS
# parameters (dotted: exploration.epsilon), as the config mapping of
# rs_behavior_recovery.registry.create("non_symbolic", config), and as overrides of a
# method (non_symbolic/egreedy,selection=fixed,k=50).
exploration:
  scheme: egreedy       # thesis 4.6: epsilon-greedy for the non-symbolic recoverer
  epsilon: 0.05         # probability of a random choice
  n: 25                 # naive only
  keep_learning: true   # naive only
  alpha: 0.05           # ie only
  quantile: t           # ie only
rule: neighbours        # neighbours (the thesis: selection, then exploration) | discovered_states
selection: dynamic      # dynamic (5.4, appendix A) | fixed (the k nearest) | all (k = N)
k: 10                   # selection: fixed (figure 5.4 shows 10 and 50)
window: 10              # appendix A's sliding window m
min_experiences: 10     # dynamic selection starts with this many experiences
threshold: 1.0          # appendix A step 6: stop when the normalised distance exceeds it
criteria: both          # both (the lower cut-off wins) | dissimilarity | score
radius: 0.1             # discovered_states: farther than this from every snapshot: a new state
pool_k: 0               # discovered_states: also count the rewards of this many nearest snapshots
features:               # thesis 5.1: 3 x 3 areas x (20 depth + 3 x 10 colour bins) = 450
  kind: grid450         # grid450 (thesis 5.1) | hue_depth (heading-invariant, 40 values)
  grid: 3
  depth_bins: 20
  colour_bins: 10
  depth_min: 0.0        # metres; bins 0.25 m wide over [0, 5); farther depths: last bin
  depth_max: 5.0
  empty_area: zeros     # an area without finite depth: zeros (no reading) | raise
  hue_depth:            # kind: hue_depth: (8 hues + 2 greys) x 4 depth bins of what is near
    hue_bins: 8
    depth_bins: 4       # over [0, near_max)
    near_max: 3.0       # metres: farther pixels do not count
    grey_saturation: 0.25
    stride: 2           # every 2nd row and column
prefix: 128             # robot: nearest experiences ordered first (more only if needed)
situation_features: ""  # experiments: .npy of one feature vector per situation (2340, F)
