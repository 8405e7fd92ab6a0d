# Stage 5 of the blind policy (session 7): blind_gait_clock.yaml (six documented deviations from
# the paper, listed there) with a seventh:
#   unipoint train --policy blind --config policies/configs/blind_gait_track.yaml \
#     --init-from policies/checkpoints/blind_gait --action-std 0.275 --out NEW
# 7. lin_vel_xy at 1.5 instead of the paper's 0.6. Why: after 1,525 iterations (9.4 M steps)
#    the blind_gait run stepped in place: of its ~1.76 weighted reward per step, the two clock
#    terms paid 1.11 (gait_contact 0.71 of 0.8, gait_joint_reference 0.40 of 0.6) and velocity
#    tracking 0.44 of 0.6 (standing under these commands scores ~0.32), so walking could add at
#    most a sixth of what stepping in place already earned, while a fall ends all of it (falls
#    were 35-55 % of episodes). Its lin_vel_xy had been flat at ~0.42 for 300 iterations and the
#    quick bench distance fell from 0.48 m (884 iterations) to 0.14 m (1,525). At 1.5 a tracked
#    1 m/s command is worth more than both clock terms together.
num_envs: 256
threads: 2
learn_threads: 2
iterations: 100000      # effectively "until stopped": SIGINT/SIGTERM checkpoints, --resume goes on
checkpoint_every: 25
keep_snapshot_every: 500
ppo:
  schedule: adaptive
  learning_rate: 3.0e-5
  desired_kl: 0.01
network:
  init_log_std: -1.2      # overridden by --action-std
  mean_head_init_scale: 0.01
  gait_clock: true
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
    gait_stance_fraction: 0.6
    weights:
      lin_vel_xy: 1.5         # deviation 7 (the paper: 0.6)
      action_rate: -0.01
      action_smooth: -0.005
      feet_air_time: 0.5
      gait_contact: 0.8
      gait_joint_reference: 0.6
  sensors:
    self_occlusion: true
    crop_aware_casting: true
