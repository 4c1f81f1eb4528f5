name: scenario2
description: Different colours - the best solution depends on the blocking concept's type and colour.
thesis: "3.6.3"
situations: blocking
state: blocking_type_colour # nothing, or colour-type: 13 states
decisive: blocking_type_colour
best:
  rule: random_per_run      # drawn per (type, colour) at the start of every run
  choices: [push, ask, alternative_route]
  nothing: continue
attempts: 200
