# The brain's ~navigation against the dataset world (load it into the brain node's
# namespace as "navigation"): the task is one move_base goal at the entrance, which the
# world serves on move_base, and the solutions are Recovery goals to the world's own
# actions. The world's node is named "world" in the launch files and rostests.
move_base: move_base
recovery_ns: world
world: world
# The replayed failure is at the entrance: one leg, whatever the pose (the world does
# not read it).
goals:
  west: [[-2.1, 0.0, 0.0]]
  south: [[0.0, -2.1, 1.5707963267948966]]
  east: [[2.1, 0.0, 3.141592653589793]]
