# The non-symbolic recoverer of several views (docs/non_symbolic.md): the preset
# non_symbolic/views, as a settings file (e.g. for ~recoverer_config). It is the robot's
# preset: roslaunch rs_exp arena.launch recoverer:=non_symbolic runs it
# (recoverer:=non_symbolic/discovery: one view). Every key the preset sets is here with its
# tuned value (a test keeps the two equal); other keys and their defaults: non_symbolic.yaml.
rule: views             # discovered states in every view; the least log-loss view decides
views: hue+door_near_hue:0.08  # views of the hue x depth vectors, '+'-separated, name[:radius]
radius: 0.06            # a view's snapshot farther than this from all it remembers: a new state
kin: true               # a young state tries its kin's best first (the state in the other view,
                        # else the one it was opened beside) and takes the kin's record once
kin_tries: 3            # its own best agrees with a kin's best tried this often
kin_rate: 0.75          # and successful at least this share of the time
exploration:
  scheme: egreedy
  epsilon: 0.02
features:
  kind: hue_depth_doorway  # (8 hues + 2 greys) x 4 depth bins of what is near, then of
                           # what stands in front of the doorway: 80 values
