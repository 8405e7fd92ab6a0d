# DR02-class humanoid: what the URDF does not say. Read by robots/robot_config.cc (unknown keys
# are errors). Angles in rad, torques in N m, speeds in rad/s, inertias in kg m^2, lengths in m.
urdf: dr02.urdf
package_path: [..]          # package://dr02/... resolves to robots/dr02/...
base_height: 0.885          # base-height target of the default stance (paper)
action_scale: 0.25
physics_dt: 0.005           # the step at which the gains and armature below are stable (README)
self_collision: true

# kp, kd: the PD gains; armature: reflected rotor inertia added about the joint axis, which keeps
# the explicit PD stable at 5 ms (kd dt / I_eff well below 2 on the light distal links);
# torque_speed: peak torque up to knee_speed, then linear to zero at max_speed (peak_torque must
# not exceed the URDF effort limit). The leg pitch gains are stiff so that the robot stands under
# PD alone (2 kp_ankle > m g h_CoM ~ 625 N m/rad); kd is capped by the explicit 5 ms step (knee
# kd 36 already blows up; 24 x 1.2 DR stays stable). See robots/README.md.
actuator_types:
  hip_pitch:   {kp: 400, kd: 16, armature: 0.05,  torque_speed: {peak_torque: 250, knee_speed: 7, max_speed: 12}}
  hip_roll:    {kp: 300, kd: 6,   armature: 0.05,  torque_speed: {peak_torque: 200, knee_speed: 7, max_speed: 12}}
  hip_yaw:     {kp: 200, kd: 5,   armature: 0.03,  torque_speed: {peak_torque: 120, knee_speed: 8, max_speed: 14}}
  knee:        {kp: 900, kd: 24, armature: 0.06,  torque_speed: {peak_torque: 300, knee_speed: 7, max_speed: 12}}
  ankle_pitch: {kp: 800, kd: 10,  armature: 0.05,  torque_speed: {peak_torque: 150, knee_speed: 7, max_speed: 12}}
  ankle_roll:  {kp: 150, kd: 4,   armature: 0.02,  torque_speed: {peak_torque: 80,  knee_speed: 7, max_speed: 12}}
  waist_yaw:   {kp: 300, kd: 6,   armature: 0.05,  torque_speed: {peak_torque: 150, knee_speed: 7, max_speed: 12}}
  waist_roll:  {kp: 300, kd: 6,   armature: 0.05,  torque_speed: {peak_torque: 150, knee_speed: 7, max_speed: 12}}
  waist_pitch: {kp: 300, kd: 12,  armature: 0.05,  torque_speed: {peak_torque: 200, knee_speed: 7, max_speed: 12}}
  shoulder:    {kp: 100, kd: 2.5, armature: 0.02,  torque_speed: {peak_torque: 80,  knee_speed: 8, max_speed: 14}}
  shoulder_yaw: {kp: 60, kd: 1.5, armature: 0.015, torque_speed: {peak_torque: 40,  knee_speed: 9, max_speed: 16}}
  elbow:       {kp: 60,  kd: 1.5, armature: 0.015, torque_speed: {peak_torque: 60,  knee_speed: 9, max_speed: 16}}
  wrist:       {kp: 20,  kd: 0.5, armature: 0.005, torque_speed: {peak_torque: 20,  knee_speed: 12, max_speed: 20}}
  head:        {kp: 30,  kd: 1.0, armature: 0.005, torque_speed: {peak_torque: 10,  knee_speed: 4, max_speed: 6}}

# the 23 joints the policy drives, in action order; default: the stance (knees bent so that the
# pelvis origin stands at base_height with the soles flat: 0.13 + 0.78 cos(0.254) = 0.885)
driven_joints:
  - {name: left_hip_pitch_joint,    actuator: hip_pitch,   default: -0.254}
  - {name: left_hip_roll_joint,     actuator: hip_roll,    default: 0.0}
  - {name: left_hip_yaw_joint,      actuator: hip_yaw,     default: 0.0}
  - {name: left_knee_joint,         actuator: knee,        default: 0.508}
  - {name: left_ankle_pitch_joint,  actuator: ankle_pitch, default: -0.254}
  - {name: left_ankle_roll_joint,   actuator: ankle_roll,  default: 0.0}
  - {name: right_hip_pitch_joint,   actuator: hip_pitch,   default: -0.254}
  - {name: right_hip_roll_joint,    actuator: hip_roll,    default: 0.0}
  - {name: right_hip_yaw_joint,     actuator: hip_yaw,     default: 0.0}
  - {name: right_knee_joint,        actuator: knee,        default: 0.508}
  - {name: right_ankle_pitch_joint, actuator: ankle_pitch, default: -0.254}
  - {name: right_ankle_roll_joint,  actuator: ankle_roll,  default: 0.0}
  - {name: waist_yaw_joint,         actuator: waist_yaw,   default: 0.0}
  - {name: waist_roll_joint,        actuator: waist_roll,  default: 0.0}
  - {name: waist_pitch_joint,       actuator: waist_pitch, default: 0.0}
  - {name: left_shoulder_pitch_joint,  actuator: shoulder,     default: 0.0}
  - {name: left_shoulder_roll_joint,   actuator: shoulder,     default: 0.12}
  - {name: left_shoulder_yaw_joint,    actuator: shoulder_yaw, default: 0.0}
  - {name: left_elbow_joint,           actuator: elbow,        default: -0.25}
  - {name: right_shoulder_pitch_joint, actuator: shoulder,     default: 0.0}
  - {name: right_shoulder_roll_joint,  actuator: shoulder,     default: -0.12}
  - {name: right_shoulder_yaw_joint,   actuator: shoulder_yaw, default: 0.0}
  - {name: right_elbow_joint,          actuator: elbow,        default: -0.25}

# the 8 joints held at zero by the same PD law (target 0, nominal gains)
locked_joints:
  - {name: left_wrist_yaw_joint,    actuator: wrist}
  - {name: left_wrist_pitch_joint,  actuator: wrist}
  - {name: left_wrist_roll_joint,   actuator: wrist}
  - {name: right_wrist_yaw_joint,   actuator: wrist}
  - {name: right_wrist_pitch_joint, actuator: wrist}
  - {name: right_wrist_roll_joint,  actuator: wrist}
  - {name: head_yaw_joint,          actuator: head}
  - {name: head_pitch_joint,        actuator: head}

# base, torso, hips (hip housings), knees (the thigh carries the knee cap), shoulders, head
illegal_contact_links: [pelvis, torso_link, left_hip_roll_link, right_hip_roll_link,
                        left_thigh_link, right_thigh_link, left_shoulder_roll_link,
                        right_shoulder_roll_link, head_link]
feet: [left_foot_link, right_foot_link]
sensor_frames: [jt128, d435i_front, d435i_rear]

# points inside this box (base frame) are the robot's own trunk and are dropped by the point
# pipeline: pelvis, torso, neck and head, not the swinging arms and legs
torso_box: {min: [-0.14, -0.20, -0.10], max: [0.16, 0.20, 0.90]}

# physics domain randomization (paper): one draw per episode from a kDomainRandomization stream
randomization:
  enabled: true
  kp_scale: [0.8, 1.2]
  kd_scale: [0.8, 1.2]
  motor_strength: [0.9, 1.1]
  link_mass_scale: [0.9, 1.1]
  payload_kg: [-1.0, 3.0]
  com_offset_max: [0.03, 0.03, 0.03]
  friction: [0.3, 1.1]
