name: scenario3
description: Different locations - as scenario 2, with distractors at the other positions.
thesis: "3.6.4"
situations: all             # all 2340 situations, 1560 of them with distractors
state: full_scene           # the label is the full scene, distractors included
decisive: blocking_type_colour  # only the blocking concept's type and colour decide
best:
  rule: random_per_run      # only the blocking concept matters
  choices: [push, ask, alternative_route]
  nothing: continue
attempts: 200
