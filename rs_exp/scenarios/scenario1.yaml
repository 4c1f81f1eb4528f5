name: scenario1
description: Basic concepts - nothing, or one box, ball or person blocks the entrance.
thesis: "3.6.2"
situations: blocking        # the 780 situations without distractors
state: blocking_type        # nothing | ball | box | person: 4 states
decisive: blocking_type     # what decides the best solution: the state itself
best:
  rule: by_type
  solutions:
    nothing: continue
    ball: push
    box: alternative_route
    person: ask
attempts: 200
