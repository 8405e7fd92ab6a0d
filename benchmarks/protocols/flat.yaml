# The flat track of issue 9's training notes (policies/checkpoints/README.md, since session 8):
# can a policy walk at all, before any obstacle? Every level 0 of the eight terrains puts its
# obstacle ~2 m after the start, and slope level 0 is an 11 degree incline, so the quick protocol
# cannot tell a policy that walks from one that only survives. A slope of 0.01 degrees is flat to
# within a millimetre over the ramp (the slope generator needs a positive incline).
name: flat
description: >
  One flat track (a 0.01 degree slope), eight environments, one rollout each, forward command
  1.0 m/s: whether a policy walks to the goal line without obstacles. Not the paper's.
run_seed: 0
methods: [blind]
settings:
  - {name: flat, terrain: slope, incline_deg: 0.01}
training_seeds: 1
envs: 8
rollouts: 1
command_vx_mps: 1.0
