# The paper's simulation protocol: every method on the eight terrains at the hardest level,
# 5 training seeds x 100 environments x 10 rollouts = 5,000 episodes per cell, forward command.
name: paper
description: >
  The paper's Table of simulation success: hardest level (9) of each terrain, 5 training seeds x
  100 environments x 10 rollouts per cell, forward command 1.0 m/s.
run_seed: 0
methods: [unipoint, blind, height_sampling, depth_cnn, concat]
terrains: all
levels: [9]
training_seeds: 5
envs: 100
rollouts: 10
command_vx_mps: 1.0
