# Below the paper's level 0: the climbing terrains with obstacles a third to a fifth of level 0's,
# levels 0 and 1 of the training grid of policies/configs/perceptive_upright_low_start.yaml
# (session 20). Every policy of sessions 15-19 stops in front of the paper's level 0 (10 cm
# steps and boxes, 25 cm platform and barrier, an 11 degree incline) and stands there; this asks
# whether it stops at any obstacle at all, or only at those that high. Not the paper's.
name: low_obstacles
description: >
  Stairs, platform, slope, discrete obstacles and barrier below the paper's level 0 (exact
  values: 3 and 6 cm steps, 3 and 5 cm boxes, 5 and 14 cm platform, 5 and 11 cm barrier,
  rise/run 0.05 and 0.11), eight environments each, one rollout, forward command 1.0 m/s (80 episodes). Not the paper's.
run_seed: 0
methods: [blind]
settings:
  - {name: stairs_3cm, terrain: stairs, step_height: 0.03}
  - {name: stairs_6cm, terrain: stairs, step_height: 0.06}
  - {name: platform_5cm, terrain: platform, platform_height: 0.05}
  - {name: platform_14cm, terrain: platform, platform_height: 0.139}
  - {name: slope_5pct, terrain: slope, incline_rise_over_run: 0.05}
  - {name: slope_11pct, terrain: slope, incline_rise_over_run: 0.111}
  - {name: discrete_3cm, terrain: discrete, obstacle_height: 0.03}
  - {name: discrete_5cm, terrain: discrete, obstacle_height: 0.052}
  - {name: barrier_5cm, terrain: barrier, barrier_height: 0.05}
  - {name: barrier_11cm, terrain: barrier, barrier_height: 0.111}
training_seeds: 1
envs: 8
rollouts: 1
command_vx_mps: 1.0
