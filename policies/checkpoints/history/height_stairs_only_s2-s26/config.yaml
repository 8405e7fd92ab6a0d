# The stairs-only probe of session 26: perceptive_upright_low_start.yaml (the low start of
# session 20, deviations 1-15 and 17) and one more:
#   deviation 22: curriculum.terrain_weights: stairs only. All 256 environments are stairs,
#   starting at the grid's 3 cm level 0 and promoted as usual (6 cm is the grid's level 1).
#   Why: after 1002 and 1500 iterations of the low start, both seeds climb the 3 cm stairs and
#   none the 6 cm ones, on 0.30, 0.40 or 0.50 m treads alike (benchmarks/protocols/
#   stairs_tread.yaml): the robot marks time in front of the first riser. Only 4-6 of the 32
#   stairs environments were at level 1 at any time. Is it the lack of 6 cm episodes? Not a recipe
#   to adopt (the other seven types are not trained), a probe of what the policy can learn.
#   unipoint train --policy height --config policies/configs/perceptive_upright_low_start_stairs_only.yaml \
#     --init-from RUN_AT_1500 --action-std 0.28 --seed 1 \
#     --iterations 270 --out NEW
#   RUN_AT_1500: the run folder (with trainer_state.pt) of history/height_low_start{,_s2}-1500-s26.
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
  terrain_weights:          # deviation 22 (the paper: equal)
    stairs: 1
    platform: 0
    gap: 0
    slope: 0
    discrete: 0
    beam: 0
    stones: 0
    barrier: 0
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
