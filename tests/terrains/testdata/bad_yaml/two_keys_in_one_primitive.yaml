primitives:
  - box: {min: [0, 0, 0], max: [8, 1, 1]}
    ramp: {min: [0, 0, 0], max: [8, 1], top_z: [0, 1]}
