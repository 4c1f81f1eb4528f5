# The non-symbolic recoverer of discovered states (docs/non_symbolic.md): the preset
# non_symbolic/discovery, as a settings file (e.g. for ~recoverer_config; the brain runs
# the preset with roslaunch rs_exp arena.launch recoverer:=non_symbolic/discovery).
# Keys and defaults: non_symbolic.yaml.
rule: discovered_states # each failure joins the state of its nearest snapshot, or opens one
radius: 0.1             # farther than this from every stored snapshot: a new state
pool_k: 0               # also count the rewards of this many nearest snapshots (0: off)
exploration:
  scheme: egreedy
  epsilon: 0.02
features:
  kind: hue_depth       # heading-invariant: (8 hues + 2 greys) x 4 depth bins, 40 values
