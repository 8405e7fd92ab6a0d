primitives:
  - box: {min: [0, 0, 1], max: [1, 1, 0]}
