# The early checkpoints of issue 9 (policies/checkpoints/) fail almost everywhere above level 1,
# so comparing two of them on the paper's level 9, or on quick's 16 episodes per level, says
# little. This one spends its episodes where they can still differ: every terrain at levels 0 and
# 1, twelve episodes each, 192 in all, paired across methods (and across runs of the same run
# seed: `unipoint compare A B`). About 10 minutes for a perceptive policy on 2 cores, 1 for a blind one.
name: easy
description: >
  Every terrain at the two easiest levels, twelve episodes each (192), for paired comparisons of
  early checkpoints with `unipoint compare`.
run_seed: 0
methods: [blind]
terrains: all
levels: [0, 1]
training_seeds: 1
envs: 12
rollouts: 1
command_vx_mps: 1.0
