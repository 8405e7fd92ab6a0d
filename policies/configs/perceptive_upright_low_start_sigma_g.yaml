# The base-orientation test of session 25: perceptive_upright_low_start.yaml (the low start of
# session 20, deviations 1-15 and 17) and one more:
#   deviation 21: env.rewards.sigma_g 0.25 (the paper: 1.0). The base-orientation penalty
#   1 - exp(-|g_B - (0,0,-1)|^2 / sigma_g^2) at its weight of -1 then costs 0.15 for a 0.1 rad
#   tilt of the pelvis, against 0.01 at the paper's sigma.
#   Why: on the 3 cm stairs the height low start climbs leaning back. In the four replays of
#   height_low_start/ of session 23 (render --type stairs_3cm --env 0..3 --trajectory) the pelvis
#   pitch, in means over 1 s, is -0.01 to -0.07 rad (nose up) on the flat approach and -0.06 to
#   -0.21 rad over the flight (lowest -0.22 to -0.29 in the three that did not fall); the
#   flush-sole runs of session 24 climb the same way. Its weight stays behind the foot it has just
#   put on the higher tread. At the paper's sigma a 0.15 rad lean costs 0.02 of a step's reward.
#   Does an upright pelvis bring the weight over the higher foot?
#   unipoint train --policy height --config policies/configs/perceptive_upright_low_start_sigma_g.yaml \
#     --init-from policies/checkpoints/blind_gait --action-std 0.275 --seed 1 --iterations 270 --out NEW
num_envs: 256
threads: 2
learn_threads: 1
update_workers: 2
update_chunk_samples: 48  # the update 1.4x faster (docs/training.md, "Update chunks")
iterations: 100000      # effectively "until stopped": SIGINT/SIGTERM checkpoints, --resume goes on
# A checkpoint every 10 iterations: ~11 min of UniPoint training on 2 cores. Checkpoints no longer
# end the running episodes (session 12: a resume replays them, docs/training.md "Exact resume");
# until then this file said 42 (20.2 s of simulated time, more than any tile's time limit of
# 9-17 s), after session 11's first try of 5 had cut every episode at 2.4 s.
checkpoint_every: 10
keep_snapshot_every: 500
ppo:
  schedule: adaptive
  learning_rate: 3.0e-5
  desired_kl: 0.01
  symmetry_loss_weight: 0.05  # deviation 12 (the paper: none)
  # Since session 16: the mirror loss on a quarter of each minibatch (docs/training.md), the
  # update 1.5x and UniPoint's iteration 1.3x faster. Runs begun before it keep their own copy
  # of this file (config.yaml in the run folder); where one was switched, its card says when.
  symmetry_sample_fraction: 0.25
network:
  init_log_std: -1.2      # overridden by --action-std
  mean_head_init_scale: 0.01
  gait_clock: true
curriculum:
  max_initial_level: 0
  level0_values:            # deviation 17 (the paper's level 0 in brackets)
    step_height: 0.03            # m (0.10)
    platform_height: 0.05        # m (0.25)
    incline_rise_over_run: 0.05  # (0.20)
    obstacle_height: 0.03        # m (0.10)
    barrier_height: 0.05         # m (0.25)
env:
  commands:
    vx_mps: [0.0, 1.0]
    vy_mps: [-0.2, 0.2]
    yaw_rate_radps: [-0.5, 0.5]
    heading_hold_fraction: 1.0  # deviation 11 (deviation 9: 0.5; the paper draws every yaw rate)
  rewards:
    sigma_g: 0.25             # deviation 21 (the paper: 1.0)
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
