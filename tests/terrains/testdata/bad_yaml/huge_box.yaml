primitives:
  - box: {min: [0, 0, 0], max: [2e7, 1, 1]}
