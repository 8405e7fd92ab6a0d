# Only primitives: start, goal, time limit and bounds come from the defaults.
primitives:
  - box: {min: [0, -1, -1], max: [6, 1, 0.25]}
