# robot.yaml of the small test biped: nothing in the loader is specific to DR02
urdf: mini_biped.urdf
base_height: 0.5
actuator_types:
  leg:  {kp: 80, kd: 2, armature: 0.01, torque_speed: {peak_torque: 60, knee_speed: 5, max_speed: 10}}
  neck: {kp: 5, kd: 0.2, armature: 0.002, torque_speed: {peak_torque: 5, knee_speed: 5, max_speed: 10}}
driven_joints:
  - {name: l_hip, actuator: leg, default: -0.2}
  - {name: l_knee, actuator: leg, default: 0.4}
  - {name: l_ankle, actuator: leg, default: -0.2}
  - {name: r_hip, actuator: leg, default: -0.2}
  - {name: r_knee, actuator: leg, default: 0.4}
  - {name: r_ankle, actuator: leg, default: -0.2}
locked_joints:
  - {name: neck, actuator: neck}
illegal_contact_links: [base_link, head]
feet: [l_foot, r_foot]
sensor_frames: [imu]
