# The ablation rows, with the absolute velocity error at a 1 m/s command and the illegal-contact
# ratio (ablation_metrics.csv).
name: ablation
description: >
  UniPoint against its ablations at the hardest level of every terrain, 1.0 m/s forward command.
run_seed: 0
methods: [unipoint, no_foot_sole_scan, no_velocity_decomposition, standard_attention, voxel_0.05m, voxel_0.2m]
terrains: all
levels: [9]
training_seeds: 1
envs: 50
rollouts: 2
command_vx_mps: 1.0
