# Stage 9 of the blind policy (session 9): blind_gait_symmetric.yaml (twelve documented deviations
# from the paper, listed there and in the files it names) with one more:
#   unipoint train --policy blind --config policies/configs/blind_gait_ramp.yaml \
#     --init-from RUN_OF_blind_gait_symmetric --action-std 0.275 --out NEW
# 13. rewards.gait_ramp_s 0.8: gait_contact and gait_joint_reference scale with min(1, episode
#    time / 0.8 s), one gait period. Why: the clock starts every episode at phase 0, where the
#    schedule wants the right foot in the air 0.08 s later. The session-8 policy meets it with a
#    kick that turns the standing robot ~1 rad to the right within 0.4 s (yaw rate down to -6
#    rad/s), and so starts every episode walking diagonally. The symmetry loss (deviation 12) did
#    not remove the kick: 170 iterations later the policy was 7x more symmetric (loss 2.2 -> 0.3)
#    and still turned -0.8 to -1.0 rad in its first 0.3 s (peak yaw rate -8 to -10 rad/s;
#    slope level 0, seeds 0-3). A mirror-symmetric policy may still kick: the start at phase 0
#    has its mirror image at phase 0.5, which no episode starts from. With the ramp, the first
#    swing can come later at little cost.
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
  symmetry_loss_weight: 0.05  # deviation 12 (the paper: none)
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
    gait_ramp_s: 0.8          # deviation 13 (the gait terms are not the paper's); one period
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
