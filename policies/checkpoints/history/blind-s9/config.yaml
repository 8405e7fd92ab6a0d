# Stage 7 of the blind policy (session 9): blind_gait_straight.yaml (ten documented deviations
# from the paper, listed there and in the files it names) with one more:
#   unipoint train --policy blind --config policies/configs/blind_gait_heading.yaml \
#     --init-from policies/checkpoints/blind_gait --action-std 0.275 --out NEW
# 11. commands.heading_hold_fraction 1.0 instead of 0.5: every training command holds the track's
#    +x heading (its yaw rate is 0.5 /s x the heading error, clipped to the drawn range, as the
#    benchmark's commands are), none draws a yaw rate. Why: a drawn yaw rate w at speed v walks
#    a circle of radius v / w (2 m at 1 m/s and 0.5 rad/s, 4 m at the mean |w| of 0.25), and the
#    training track is 4 m wide with no ground beside it, so an episode that obeys its drawn
#    yaw rate leaves the track and ends as a fall within about 4-8 s. Half of session 8's episodes
#    set following the command against surviving; its log shows yaw_rate at 0.82 of 1.25 and a
#    fall rate flat at ~0.69 over 1,126 iterations. The heading-holding commands still ask for
#    turns (up to +-0.5 rad/s) whenever the heading is off, so turning is still learned; what is
#    no longer asked for is circling.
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
    heading_hold_fraction: 1.0  # deviation 11 (deviation 9: 0.5; the paper draws every yaw rate)
  rewards:
    only_positive_total: true
    total_scale: 0.02
    gait_stance_fraction: 0.6
    yaw_rate_window_s: 0.8    # deviation 10 (the paper: each step's yaw rate); the gait period
    weights:
      lin_vel_xy: 1.5         # deviation 7 (the paper: 0.6)
      yaw_rate: 1.25          # deviation 8 (the paper: 0.5)
      action_rate: -0.01
      action_smooth: -0.005
      feet_air_time: 0.5
      gait_contact: 0.8
      gait_joint_reference: 0.6
  sensors:
    self_occlusion: true
    crop_aware_casting: true
