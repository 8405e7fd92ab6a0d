# The paper's unified training setting on a 2-core machine: all eight terrain types at once with
# the curriculum (environment i walks type i mod 8, everyone starts at level 0), domain
# randomization, observation noise and perception degradation on (the environment's defaults are
# the paper's values: engine/env_config.h, sensors/degradation.h). PPO hyperparameters are the
# paper's (policies/train_config.h). What differs from the paper, each said where it is set:
# 128 environments per update instead of 4096 (one CPU core steps ~2,000 control steps per
# second), the learning-rate schedule, the initial action noise and the clip of negative rewards.
#   unipoint train --policy blind --config policies/configs/unified.yaml --out DIR
num_envs: 128
threads: 2
# OpenBLAS threads of the update: 1.5x faster than 1 on this 2-core VM, at the price of weights
# whose low bits depend on this setting (train_config.h)
learn_threads: 2
iterations: 100000      # effectively "until stopped": SIGINT/SIGTERM checkpoints, --resume goes on
checkpoint_every: 25
keep_snapshot_every: 500
ppo:
  # The paper's fixed 3e-4 assumes 4096 environments (minibatches of ~24,600 samples). With 64
  # environments a minibatch held 384 samples, and Adam's sign-like first steps moved the policy
  # by a KL of 1 to 9 per iteration at the fixed rate (measured: 200 iterations, no learning).
  # rsl_rl's KL-adaptive rate keeps each update near desired_kl instead.
  schedule: adaptive
  learning_rate: 3.0e-4   # starting value
  desired_kl: 0.01
network:
  # std 0.37 (rsl_rl's default is 1). With std 1 the 23 noisy joint targets throw the robot within
  # 0.9 s and action_rate + action_smooth alone cost -4.4 per step, so with the clip below every
  # step reads 0 and PPO has nothing to follow; at 0.37 they cost -0.6 and a standing robot
  # still earns more than it pays for its first second (measured: mean step reward 0.04 clipped).
  init_log_std: -1.0
  mean_head_init_scale: 0.01   # first actions: the standing pose plus noise (train_config.h)
curriculum:
  max_initial_level: 0
env:
  rewards:
    # legged_gym's only_positive_rewards: each step's total clipped at zero. Without it a noisy
    # robot pays more per step (-1.4 at std 0.37, -7.7 at std 1) than it earns, ending the episode
    # is worth more than any step, and the first run (policies/checkpoints/README.md) learned to
    # fall fast. With it, a fall is never better than staying up.
    only_positive_total: true
  sensors:
    self_occlusion: true   # the robot's own links block and drop rays (point and depth policies)
