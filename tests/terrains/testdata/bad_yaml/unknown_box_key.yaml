primitives:
  - box: {min: [0, 0, 0], max: [8, 1, 1], colour: red}
