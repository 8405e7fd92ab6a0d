# Stairs of three riser heights on three tread depths (session 26). Not the paper's.
# Every generated stairs tile has 0.30 m treads (terrains/stairs.h, building-code stairs) and the
# robot's sole is 0.27 m long (robots/README.md): a whole sole fits on a tread only with its
# centre in a 3 cm window, and in replays of the height low start on the 6 cm stairs the soles
# land across a riser's edge or against the next riser, toe up, and the robot marks time in front
# of the first step. This asks how much of that is the tread: the same risers on 0.40 and 0.50 m
# treads, where 13 and 23 cm of play are left. A longer flight makes a longer tile, whose time
# limit grows with it (terrains/track_layout.h: ceil(distance / 0.5 m/s)).
name: stairs_tread
description: >
  Stairs of 3, 6 and 10 cm risers (the paper's level 0 is 10 cm) on 0.30 m treads (every
  generated stairs tile's), 0.40 m and 0.50 m, six risers up and six down, eight environments
  each, one rollout, forward command 1.0 m/s (72 episodes). Not the paper's.
run_seed: 0
methods: [blind]
settings:
  - {name: stairs_3cm_tread30, terrain: stairs, step_height: 0.03}
  - {name: stairs_3cm_tread40, terrain: stairs, step_height: 0.03, tread: 0.40}
  - {name: stairs_3cm_tread50, terrain: stairs, step_height: 0.03, tread: 0.50}
  - {name: stairs_6cm_tread30, terrain: stairs, step_height: 0.06}
  - {name: stairs_6cm_tread40, terrain: stairs, step_height: 0.06, tread: 0.40}
  - {name: stairs_6cm_tread50, terrain: stairs, step_height: 0.06, tread: 0.50}
  - {name: stairs_10cm_tread30, terrain: stairs, step_height: 0.10}
  - {name: stairs_10cm_tread40, terrain: stairs, step_height: 0.10, tread: 0.40}
  - {name: stairs_10cm_tread50, terrain: stairs, step_height: 0.10, tread: 0.50}
training_seeds: 1
envs: 8
rollouts: 1
command_vx_mps: 1.0
