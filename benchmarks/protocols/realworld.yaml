# The paper's real-world table (benchmarks/reference/paper_real_world.csv) in simulation: the nine
# settings at their physical dimensions, 20 trials each, plus backward stairs under a backward
# command. The values are set exactly (most fall between two of the ten levels) and the tiles'
# metadata says so (exact_parameters: true, level -1). realworld.csv puts the paper's real-robot
# counts beside ours.
name: realworld
description: >
  The paper's nine real-world settings and backward stairs, built in simulation at their
  physical dimensions (exact values, not rounded to a level), 20 trials each: one training seed
  x 20 environments x 1 rollout per setting, forward command 1.0 m/s (backward stairs -1.0 m/s).
run_seed: 0
methods: [unipoint, blind, height_sampling]
settings:
  - {name: stairs_20cm, terrain: stairs, step_height: 0.20}
  - {name: slope_20deg, terrain: slope, incline_deg: 20}
  - {name: platform_50cm, terrain: platform, platform_height: 0.50}
  - {name: platform_70cm, terrain: platform, platform_height: 0.70}
  - {name: gap_50cm, terrain: gap, gap_width: 0.50}
  - {name: gap_100cm, terrain: gap, gap_width: 1.00}
  - {name: beam_30cm, terrain: beam, beam_width: 0.30}
  - {name: stones_35cm_30cm, terrain: stones, stone_size: 0.35, stone_spacing: 0.30}
  - {name: barrier_45cm, terrain: barrier, barrier_height: 0.45}
  # the stairs tile is symmetric (6 up, landing, 6 down): walked backward from its far end under
  # -v_x it is the same obstacle; success = crossing the goal line in -x
  - {name: backward_stairs_20cm, terrain: stairs, step_height: 0.20, direction: backward}
training_seeds: 1
envs: 20
rollouts: 1
command_vx_mps: 1.0
