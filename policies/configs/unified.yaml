# The paper's unified training setting on a 2-core machine: all eight terrain types at once with
# the curriculum (environment i walks type i mod 8, everyone starts at level 0), domain
# randomization, observation noise and perception degradation on (the environment's defaults are
# the paper's values: engine/env_config.h, sensors/degradation.h). PPO hyperparameters are the
# paper's (policies/train_config.h). What differs from the paper: 64 environments per update
# instead of 4096, because one CPU core steps ~2,000 control steps per second.
#   unipoint train --policy blind --config policies/configs/unified.yaml --out DIR
num_envs: 64
threads: 2
iterations: 100000      # effectively "until stopped": SIGINT/SIGTERM checkpoints, --resume goes on
checkpoint_every: 25
keep_snapshot_every: 500
ppo:
  # The paper's fixed 3e-4 assumes 4096 environments (minibatches of ~24,600 samples). With 64
  # environments a minibatch holds 384 samples, and Adam's sign-like first steps moved the policy
  # by a KL of 1 to 9 per iteration at the fixed rate (measured: 200 iterations, no learning).
  # rsl_rl's KL-adaptive rate keeps each update near desired_kl instead.
  schedule: adaptive
  learning_rate: 3.0e-4   # starting value
  desired_kl: 0.01
curriculum:
  max_initial_level: 0
env:
  rewards:
    # legged_gym's only_positive_rewards clip exists (only_positive_total) but stays off: at the
    # start every step of a flailing robot is negative (about -23, of it -15 foot impact), so the
    # clip would give PPO zero reward everywhere. The first run, without it, learned to fall fast.
    # Open question for the next run: the foot-impact term's size (policies/checkpoints/README.md).
    only_positive_total: false
  sensors:
    self_occlusion: true   # the robot's own links block and drop rays (point and depth policies)
