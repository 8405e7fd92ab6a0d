# Stage 10 of the blind policy (session 10): blind_gait_ramp.yaml (thirteen documented deviations
# from the paper, listed there and in the files it names) with one more:
#   unipoint train --policy blind --config policies/configs/blind_gait_upright.yaml \
#     --init-from RUN_OF_blind_gait_ramp --action-std 0.275 --out NEW
# 14. rewards.weights.joint_deviation -0.1 on the waist, the arms and the hip yaw and roll:
#    -0.1 x sum |q - q_default| (rad) per step, Isaac Lab's joint_deviation_l1 on the joint groups
#    its humanoid configs penalise (G1: -0.1 on each group, in the same dt-scaled units as our
#    total_scale 0.02). Why: the session-9 policy (the ramp, deviation 13, did not remove its
#    start kick) drives waist_yaw to a 1.3 rad target within 0.22 s of every start, left hip yaw
#    to 0.8 rad and roll to 0.6 rad, the shoulder yaws to -+0.5 rad; the upper body's swing turns
#    the pelvis -0.67 rad, and the robot then walks with its waist twisted. Nothing else in the
#    reward asks the upper body to hold its stance. The paper's table has no such term.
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
      joint_deviation: -0.1   # deviation 14 (the paper: none)
    joint_deviation_joints:
      - "waist_(yaw|roll|pitch)_joint"
      - "(left|right)_shoulder_(pitch|roll|yaw)_joint"
      - "(left|right)_elbow_joint"
      - "(left|right)_hip_(yaw|roll)_joint"
  sensors:
    self_occlusion: true
    crop_aware_casting: true
