primitives:
  - box: {min: [0, 0, 0], max: [2, 1, 1]}
