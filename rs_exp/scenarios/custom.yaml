name: custom
description: Something always blocks; blue or green objects are pushed, red or yellow ones asked.
thesis: "6.3.4"
situations: blocking_something  # the 720 situations with a blocking concept, no distractors
state: blocking_type_colour     # 12 states
decisive: blocking_colour        # only the colour decides: 4 states
best:
  rule: by_colour
  solutions:
    blue: push
    green: push
    red: ask
    yellow: ask
attempts: 200
