# Success by level: every level 0..9 of every terrain.
name: levels
description: Every level 0..9 of every terrain, 1 seed x 20 environments x 2 rollouts per cell.
run_seed: 0
methods: [unipoint, blind, height_sampling, depth_cnn, concat]
terrains: all
levels: all
training_seeds: 1
envs: 20
rollouts: 2
command_vx_mps: 1.0
