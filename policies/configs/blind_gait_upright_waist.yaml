# Stage 11 of the blind policy (session 11): blind_gait_upright.yaml (fourteen documented
# deviations from the paper, listed there and in the files it names) with one more:
#   unipoint train --policy blind --config policies/configs/blind_gait_upright_waist.yaml \
#     --init-from RUN_OF_blind_gait_upright --action-std 0.275 --out NEW
# 15. joint_deviation_joints as a map of scales: waist_yaw_joint x4, the other fourteen joints x1
#    (so -0.4 x |q_waist_yaw| per step). Why: after 586 iterations of deviation 14 (session 10's
#    run s10) the policy still walks with the waist turned 1.31 rad (75 deg) from the pelvis (its
#    source, session 9's, 1.80 rad), and both D435i ride on torso_link: a camera-reading policy
#    warm-started from such a gait would look sideways. The 15-joint sum fell 5.4 -> 3.6 rad but
#    was still falling slowly; the waist carries the largest share, so it gets the largest scale.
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
    joint_deviation_joints:   # deviation 15: pattern -> scale, the first matching pattern wins
      "waist_yaw_joint": 4.0
      "waist_(roll|pitch)_joint": 1.0
      "(left|right)_shoulder_(pitch|roll|yaw)_joint": 1.0
      "(left|right)_elbow_joint": 1.0
      "(left|right)_hip_(yaw|roll)_joint": 1.0
  sensors:
    self_occlusion: true
    crop_aware_casting: true
