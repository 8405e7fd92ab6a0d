# Test-time point loss with the training dropout operator, and whole-modality failures, on the
# four exteroception-heavy terrains at the hardest level. The conditions reach UniPoint's points,
# (since session 14) the depth CNN's images and (since session 16) height sampling's map, whose
# samples take the same dropout and outliers; the map is cast from the terrain, so a failed LiDAR
# or camera leaves it as it is (docs/observation.md, "height_map"). Every condition of an
# episode runs its nominal twin's seed (paired, since session 15): a row's difference from the
# nominal one is the condition's doing, not other draws.
name: degradation
description: >
  Test-time point loss 0-25% (the training dropout operator) and modality failures on stairs,
  beam, stones and barrier at level 9.
run_seed: 0
methods: [unipoint, height_sampling, depth_cnn]
terrains: [stairs, beam, stones, barrier]
levels: [9]
conditions:
  - {name: nominal}
  - {name: point_loss_4.5, degradation: {dropout: 0.045}}
  - {name: point_loss_10, degradation: {dropout: 0.10}}
  - {name: point_loss_15, degradation: {dropout: 0.15}}
  - {name: point_loss_20, degradation: {dropout: 0.20}}
  - {name: point_loss_25, degradation: {dropout: 0.25}}
  - {name: lidar_off, degradation: {lidar_off: true}}
  - {name: cameras_off, degradation: {camera_front_off: true, camera_rear_off: true}}
training_seeds: 1
envs: 50
rollouts: 2
command_vx_mps: 1.0
