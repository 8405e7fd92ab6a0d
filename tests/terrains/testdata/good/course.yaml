# A hand-made course: start ground, a ramp up to 0.4 m, a plank over a pit, goal ground.
start: {x: 1.0, y: 0.0, yaw: 0.0}
goal_x: 9.0
time_limit_s: 25
track_bounds: {x_min: 0, x_max: 10, y_min: -1.5, y_max: 1.5}
pit_floor_z: -1.5
difficulty: {ramp_height: 0.4}
primitives:
  - box: {min: [0, -1.5, -1.5], max: [3, 1.5, 0], surface: ground}
  - ramp: {min: [3, -1.5, -1.5], max: [5, 1.5], top_z: [0, 0.4]}
  - box: {min: [5, -1.5, -1.5], max: [6, 1.5, 0.4]}
  - plate: {min: [6, -1.5], max: [7, 1.5], z: -1.5, surface: pit_floor}
  - box: {center: [6.5, 0, -0.55], size: [1.0, 0.4, 1.9]}  # the plank: top at 0.4 m
  - box: {min: [7, -1.5, -1.5], max: [10, 1.5, 0.4], surface: ground}
