name: distance
description: Nothing blocks the entrance and a ball is there; a distant ball needs nothing, a nearby one must be pushed.
situations: (¬∃x(Nearby(x) ∧ Middle(x))) ∧ ∃x Ball(x)  # 108 situations
state: full_scene           # the robot's ground truth: every concept, as in scenario 3
decisive: ∃x Ball(x)        # what decides: the ball at its distance and location (18 states)
best:
  - when: ∃x(Ball(x) ∧ Nearby(x))
    solution: push          # a nearby ball, on the left or on the right
  - otherwise: continue     # a distant ball; boxes and persons elsewhere do not matter
attempts: 200
draw: state
