# The paper's occlusion test: the 360-degree LiDAR fully covered (a bag over it), only the two
# depth cameras left, on 20 cm stairs up and down and a 40 cm platform. Covering the LiDAR is
# the modality-failure operator (lidar_off: every LiDAR point, its outliers included, removed
# before the point pipeline). The nominal condition runs beside it for comparison.
name: occlusion
description: >
  LiDAR fully covered (its points removed by the modality-failure operator), depth cameras only,
  on 20 cm stairs (up and down in one track) and a 40 cm platform (up and down), 20 trials each,
  with the nominal condition beside it.
run_seed: 0
methods: [unipoint]
settings:
  - {name: stairs_20cm, terrain: stairs, step_height: 0.20}
  - {name: platform_40cm, terrain: platform, platform_height: 0.40}
conditions:
  - {name: nominal}
  - {name: lidar_covered, degradation: {lidar_off: true}}
training_seeds: 1
envs: 20
rollouts: 1
command_vx_mps: 1.0
