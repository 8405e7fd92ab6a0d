# Stage 4 of the blind policy (session 6): the stage-3 recipe (blind_walk_stage.yaml, whose four
# deviations from the paper stay) plus a gait clock, a fifth documented deviation:
#   unipoint train --policy blind --config policies/configs/blind_gait_clock.yaml \
#     --init-from DIR --action-std 0.3 --out NEW
# 5. network.gait_clock: the actor and critic also read (sin, cos) of the gait phase
#    (ObsField::kGaitClock, period 0.8 s from each episode's start), and the gait_contact term
#    pays for each foot whose contact matches the phase's schedule (each foot down for 60% of
#    the period, the two half a period apart; both down under a standing command). Humanoid
#    work with a clock input uses this form (e.g. Unitree's rl_gym "contact" term); the paper's
#    blind baseline has no clock. Why: the two stage-3 runs of session 5 (6.6 M steps) learned to
#    stand more surely and never to step: no term of the paper's table pays for lifting a foot,
#    and the air-time aid pays only once a foot is up, which a standing policy's small action
#    noise rarely makes happen. The schedule pays for every step in which the scheduled foot is
#    off the ground: a standing robot matches 60% of it, a stepping one 100%, at 0.8 x 0.4 = 0.32
#    per step, about what walking adds to lin_vel_xy at a 0.5 m/s command.
# 6. gait_joint_reference at 0.6: the hip pitch, knee and ankle pitch of both legs against a
#    swing reference of the same clock (Humanoid-Gym's form, exp(-2 |q - q_ref|); the knee bends
#    by up to 0.5 rad in its leg's swing, the hip and ankle by half that the other way). Why:
#    gait_contact alone (this file's first run, 150 iterations, 0.9 M steps from session 5's
#    stage 3b) stayed at what standing scores (0.48 weighted against 0.48 at the start): it pays
#    only once a foot is off the ground. The reference pays for the first degree of knee bend.
# A warm start from a run without the clock adds it with zero weights (nets::copy_adding_gait_clock),
# so the first iteration acts as the source did.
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
      action_rate: -0.01
      action_smooth: -0.005
      feet_air_time: 0.5
      gait_contact: 0.8
      gait_joint_reference: 0.6
  sensors:
    self_occlusion: true
    crop_aware_casting: true
