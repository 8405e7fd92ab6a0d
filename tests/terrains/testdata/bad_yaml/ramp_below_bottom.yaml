primitives:
  - ramp: {min: [0, 0, 0], max: [8, 1], top_z: [-1, 1]}
