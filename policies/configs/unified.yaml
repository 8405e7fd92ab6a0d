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
# The update split over 2 data-parallel workers, each with one OpenBLAS thread (train_config.h):
# on this 2-core VM faster than 2 OpenBLAS threads for every kind (end to end: blind 1.08x,
# UniPoint 1.45x, depth CNN 1.8x; results/perf/train.md), at the price of weights whose low bits
# depend on the setting
learn_threads: 1
update_workers: 2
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
  # std 0.135 (rsl_rl's default is 1). The noise itself is what a standing robot pays for: at std
  # 1 action_rate + action_smooth alone cost -4.4 per step and it falls within 0.9 s; at 0.37 the
  # noise-driven terms still cost -1.9 against +0.6 of tracking, so under the clip below nearly
  # every step read 0 (30 iterations, 95k steps: mean step reward 0.02, no learning). At 0.135
  # the clipped step reward is 0.25-0.5 and episodes last 3-4 s, so a fall costs reward.
  init_log_std: -2.0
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
    # legged_gym multiplies every weight by the policy step, 0.02 s: returns O(1), which PPO's
    # value clip (0.2 per update) can follow. At 1 the critic of the second run trailed returns of
    # ~30 by ~150 updates (value loss ~10) and 84 iterations learned nothing (engine/rewards.h).
    total_scale: 0.02
  sensors:
    self_occlusion: true   # the robot's own links block and drop rays (point and depth policies)
    # LiDAR rays that cannot land in reach of the crop box are not cast (the default; the same
    # points, tokens and depth images as full casting, bit for bit: engine/sensor_rig.h)
    crop_aware_casting: true
