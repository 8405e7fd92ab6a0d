# Stage 6 of the blind policy (session 8): blind_gait_track.yaml (seven documented deviations
# from the paper, listed there and in the files it names) with three more:
#   unipoint train --policy blind --config policies/configs/blind_gait_straight.yaml \
#     --init-from policies/checkpoints/blind_gait --action-std 0.275 --out NEW
# (session 8 warm-started from the 244-iteration run with 8 and 9 alone; see the card)
# Why: blind_gait at 587 iterations walks at 0.7-0.9 m/s, but in circles. On a flat track at a
# 1 m/s command it turns left at ~1 rad/s whatever its yaw-rate command (a heading hold asking
# -1.2 rad/s did not stop it), and comes back to its start every ~6 s, which is why the quick
# bench measured 0.7 m in 13 s. The training log agrees: yaw_rate paid 0.145 of its 0.5 (a
# ~0.7 rad/s error) for the whole run while lin_vel_xy, measured in the heading frame, paid 0.81
# of its weight. Turning costs it 0.36 per step and walking straight gains nothing else, and
# robots that circle never pass the track's midpoint, so the curriculum stayed at level 0.
# 8. yaw_rate at 1.25 instead of 0.5: the paper's yaw-to-linear ratio (0.5 / 0.6) again, after
#    deviation 7 raised lin_vel_xy to 1.5.
# 9. commands.heading_hold_fraction 0.5: half the episodes' yaw-rate commands hold the track's
#    +x heading (gain 0.5 /s, clipped to the drawn range), as the benchmark's fixed commands do;
#    the other half draw a yaw rate as the paper does. A circling robot then meets a command it
#    cannot ignore, and the curriculum's tracks are walked along their length.
# 10. rewards.yaw_rate_window_s 0.8: the yaw-rate term tracks the base's yaw rate averaged over
#    the last gait period instead of each step's. Why: 8 and 9 alone (244 iterations, 1.50 M
#    steps, /work/runs/blind-s8 of session 8) moved yaw_rate from 0.363 to only 0.39 of 1.25, and
#    the policy still circled. Its yaw rate swings +-1.2 rad/s rms with every step around a
#    0.9 rad/s mean, and under that swing the instantaneous Gaussian pays about the same for the
#    circles (0.39 at a zero command) as it would for a straight walk; averaged over one period
#    it pays 0.12 for the circles (measured on the blind_gait trajectory, `unipoint render
#    --trajectory`). The windowed term no longer pays against the swing itself.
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
    heading_hold_fraction: 0.5  # deviation 9 (the paper draws every yaw rate)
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
