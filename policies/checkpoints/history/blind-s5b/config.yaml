# Stage 3 of the blind policy (session 5): a warm start meant to turn standing into walking on a
# 2-core budget. It is the unified setting (policies/configs/unified.yaml: all eight terrain types,
# curriculum, domain randomization, observation noise) with four documented deviations from the
# paper, each a training aid for a run ~1,000x smaller than the paper's, not a change of the task:
#   unipoint train --policy blind --config policies/configs/blind_walk_stage.yaml \
#     --init-from DIR --action-std 0.3 --out NEW
# 1. action_rate and action_smooth at a quarter of the paper's weights (-0.01, -0.005 instead of
#    -0.04, -0.02). Both terms are computed on the sampled action, so they mostly price the
#    exploration noise: at std 0.265 they cost -0.30 per step (session-4 run, last 100
#    iterations), as much as walking would add to lin_vel_xy (+0.28 at a 0.5 m/s command), and
#    each run so far answered by shrinking the noise instead of stepping.
# 2. A forward-biased command range (vx 0..1 m/s, vy +-0.2, yaw +-0.5 rad/s instead of -1..1.2,
#    +-0.55, +-1.2): nearly every command asks for forward motion, so stepping forward is what
#    pays. The evaluation protocol's commands are unchanged.
# 3. The feet air-time aid (engine/rewards.h kFeetAirTime, Isaac Lab's biped form, weight 0 in
#    the paper's table) at 0.5: while one foot is down, min(its contact time, the other foot's air
#    time) capped at 0.4 s, under a command above 0.1 m/s. Session 5's first stage-3 run without
#    it (542 iterations, 3.3 M steps, 0.85 h, from the session-4 run at std 0.3) learned to stand
#    more surely (falls 37% -> 6%) while lin_vel_xy stayed at what standing scores under these
#    commands (0.33 against 0.32): nothing in the reward asked for a foot to leave the ground.
# 4. 256 environments per update (6,144 samples, minibatches of 1,536) instead of 128: the
#    KL-adaptive rate sat at its 1e-5 floor in sessions 3 and 4 because every Adam step moved the
#    policy by about the whole KL budget; larger minibatches make each of those steps better aimed.
num_envs: 256
threads: 2
learn_threads: 2
iterations: 100000      # effectively "until stopped": SIGINT/SIGTERM checkpoints, --resume goes on
checkpoint_every: 25
keep_snapshot_every: 500
ppo:
  schedule: adaptive
  learning_rate: 3.0e-5   # starting value (the previous run ended at 1.5e-5)
  desired_kl: 0.01
network:
  init_log_std: -1.2      # overridden by --action-std
  mean_head_init_scale: 0.01
curriculum:
  max_initial_level: 0
env:
  commands:
    vx_mps: [0.0, 1.0]
    vy_mps: [-0.2, 0.2]
    yaw_rate_radps: [-0.5, 0.5]
  rewards:
    only_positive_total: true
    total_scale: 0.02
    weights:
      action_rate: -0.01
      action_smooth: -0.005
      feet_air_time: 0.5
  sensors:
    self_occlusion: true
    crop_aware_casting: true
