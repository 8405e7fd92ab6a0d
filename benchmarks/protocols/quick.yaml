# The README's default: the paper's code path at a size that finishes in a few minutes on 2 cores.
name: quick
description: >
  Smoke-size run of the paper protocol: every terrain at levels 0, 4 and 9, one training seed,
  two environments, one rollout each. Not a statistically meaningful comparison.
run_seed: 0
methods: [blind]
terrains: all
levels: [0, 4, 9]
training_seeds: 1
envs: 2
rollouts: 1
command_vx_mps: 1.0
