# Stage 8 of the blind policy (session 9): blind_gait_heading.yaml (eleven documented deviations
# from the paper, listed there and in the files it names) with one more:
#   unipoint train --policy blind --config policies/configs/blind_gait_symmetric.yaml \
#     --init-from RUN_OF_blind_gait_heading --action-std 0.275 --out NEW
# 12. ppo.symmetry_loss_weight 0.05: the actor also pays for the mean squared difference between
#    its action and the mirror image of its action on the mirrored observation (left and right
#    swapped, the gait clock half a period on; engine/observation_mirror.h). Why: the session-8
#    policy twists ~1 rad to the right in its first 0.4 s of every episode (yaw rate down to
#    -6 rad/s with both feet on the ground; `unipoint render --trajectory` of slope level 0,
#    seeds 0-3), walks the next seconds diagonally while the heading hold turns it back, and leaves
#    the track's side or meets the first obstacle at an angle. Its gait is far from mirror
#    symmetric: the loss measured 1.57 on its first rollout (an rms difference of 1.25 policy
#    units, 0.31 rad, per joint), against an action noise of 0.275. The weight is small so that
#    the symmetry term does not swamp the PPO terms (surrogate ~0.01, value ~0.01) while it
#    is large.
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
