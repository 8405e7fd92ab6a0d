# Every exteroceptive input off (the modality failures of sensors/degradation.h: no LiDAR or camera
# points, depth images at the maximum range everywhere), everything else the paper's default
# environment. `unipoint bench --env-config benchmarks/env_configs/sensors_off.yaml` beside a plain
# bench of the same protocol and policy pairs every episode with its nominal twin (same seeds), so
# a difference is the policy reacting to what it sees; a blind policy's episodes come out byte for
# byte the same (policies/checkpoints/README.md, "Do they read their perception?").
sensors:
  degradation:
    lidar_off: true
    camera_front_off: true
    camera_rear_off: true
