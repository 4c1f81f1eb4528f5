name: location
description: Nothing blocks the entrance; what stands in the middle further on decides, what stands on the side is ignored.
situations: ¬∃x(Nearby(x) ∧ Middle(x))  # the 180 situations where nothing blocks the entrance
state: full_scene           # the robot's ground truth: every concept, as in scenario 3
decisive: ∃x Middle(x)      # what decides: the concept in the middle, or nothing (13 states)
best:                       # the first rule that holds wins
  - when: ∃x(Person(x) ∧ Middle(x))
    solution: ask           # a person in the middle must be asked, one on the side is ignored
  - when: ∃x(Box(x) ∧ Middle(x))
    solution: alternative_route
  - when: ∃x(Ball(x) ∧ Middle(x))
    solution: push
  - otherwise: continue     # whatever stands on the side
attempts: 200
draw: state                 # every scene alike, the empty one as one of them
