name: incremental
description: Scenario 1's four states introduced one by one in random order, a new one every 70 attempts.
thesis: "5.5.1"
situations: blocking
state: blocking_type
decisive: blocking_type
best:
  rule: by_type
  solutions:
    nothing: continue
    ball: push
    box: alternative_route
    person: ask
attempts: 280
introduce_every: 70
