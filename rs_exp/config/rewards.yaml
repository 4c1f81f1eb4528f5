# Simulated rewards (thesis 3.8.1, SPEC 2). On success the reward is 1 / (d + U(-alpha, alpha));
# on failure 0. The designated best solution of a state succeeds with its p; the safe option
# succeeds with its p in every state; any other solution fails.
safe_option: alternative_route
solutions:
  continue:          {d: 7.0,  alpha: 2.5, p: 0.9}
  push:              {d: 10.0, alpha: 2.5, p: 0.9}
  ask:               {d: 10.0, alpha: 2.5, p: 0.9}
  alternative_route: {d: 15.0, alpha: 5.0, p: 0.5}
