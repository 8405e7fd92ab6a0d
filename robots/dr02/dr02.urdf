<?xml version="1.0"?>
<!-- DR02-class 31-DoF humanoid written for UniPoint Bench by robots/tools/dr02_generate.cc; do not edit by hand. -->
<robot name="dr02">
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="9.5"/>
      <inertia ixx="0.0775833333" ixy="0" ixz="0" iyy="0.0411666667" iyz="0" izz="0.0877166667"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/pelvis.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><box size="0.18 0.28 0.14"/></geometry>
    </collision>
  </link>
  <link name="left_hip_pitch_link">
    <inertial>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00229333333" ixy="0" ixz="0" iyy="0.00288" iyz="0" izz="0.00229333333"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/left_hip_pitch_link.obj"/></geometry>
    </visual>
  </link>
  <link name="left_hip_roll_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.00246" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.00246"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/left_hip_roll_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.1"/></geometry>
    </collision>
  </link>
  <link name="left_thigh_link">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="5.2"/>
      <inertia ixx="0.0444925" ixy="0" ixz="0" iyy="0.0444925" iyz="0" izz="0.010985"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/left_thigh_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.305" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_shank_link">
    <inertial>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <mass value="3.4"/>
      <inertia ixx="0.03298" ixy="0" ixz="0" iyy="0.03298" iyz="0" izz="0.00425"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/left_shank_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
    </collision>
  </link>
  <link name="left_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.000145833333" ixy="0" ixz="0" iyy="0.000145833333" iyz="0" izz="0.000145833333"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/left_ankle_pitch_link.obj"/></geometry>
    </visual>
  </link>
  <link name="left_foot_link">
    <inertial>
      <origin xyz="0.02 0 -0.045" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00125" ixy="0" ixz="0" iyy="0.00701" iyz="0" izz="0.00776"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/left_foot_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.03 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.27 0.11 0.04"/></geometry>
    </collision>
  </link>
  <link name="right_hip_pitch_link">
    <inertial>
      <origin xyz="0 -0.02 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00229333333" ixy="0" ixz="0" iyy="0.00288" iyz="0" izz="0.00229333333"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/right_hip_pitch_link.obj"/></geometry>
    </visual>
  </link>
  <link name="right_hip_roll_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.00246" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.00246"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/right_hip_roll_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.1"/></geometry>
    </collision>
  </link>
  <link name="right_thigh_link">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="5.2"/>
      <inertia ixx="0.0444925" ixy="0" ixz="0" iyy="0.0444925" iyz="0" izz="0.010985"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/right_thigh_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.305" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_shank_link">
    <inertial>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <mass value="3.4"/>
      <inertia ixx="0.03298" ixy="0" ixz="0" iyy="0.03298" iyz="0" izz="0.00425"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/right_shank_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
    </collision>
  </link>
  <link name="right_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.000145833333" ixy="0" ixz="0" iyy="0.000145833333" iyz="0" izz="0.000145833333"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/right_ankle_pitch_link.obj"/></geometry>
    </visual>
  </link>
  <link name="right_foot_link">
    <inertial>
      <origin xyz="0.02 0 -0.045" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00125" ixy="0" ixz="0" iyy="0.00701" iyz="0" izz="0.00776"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/right_foot_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.03 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.27 0.11 0.04"/></geometry>
    </collision>
  </link>
  <link name="waist_yaw_link">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00144" ixy="0" ixz="0" iyy="0.00144" iyz="0" izz="0.00216"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/waist_yaw_link.obj"/></geometry>
    </visual>
  </link>
  <link name="waist_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.00158666667" ixy="0" ixz="0" iyy="0.00116666667" iyz="0" izz="0.00191333333"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/waist_roll_link.obj"/></geometry>
    </visual>
  </link>
  <link name="torso_link">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="0.545333333" ixy="0" ixz="0" iyy="0.448666667" iyz="0" izz="0.288666667"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/torso_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <geometry><box size="0.22 0.32 0.4"/></geometry>
    </collision>
  </link>
  <link name="left_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 0.015 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00080625" ixy="0" ixz="0" iyy="0.0010125" iyz="0" izz="0.00080625"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/left_shoulder_pitch_link.obj"/></geometry>
    </visual>
  </link>
  <link name="left_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.00103583333" ixy="0" ixz="0" iyy="0.00103583333" iyz="0" izz="0.000898333333"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/left_shoulder_roll_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.08"/></geometry>
    </collision>
  </link>
  <link name="left_upper_arm_link">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00614333333" ixy="0" ixz="0" iyy="0.00614333333" iyz="0" izz="0.00162"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/left_upper_arm_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.14"/></geometry>
    </collision>
  </link>
  <link name="left_forearm_link">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00372" ixy="0" ixz="0" iyy="0.00372" iyz="0" izz="0.00096"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/left_forearm_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.14"/></geometry>
    </collision>
  </link>
  <link name="left_wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.000125416667" ixy="0" ixz="0" iyy="0.000125416667" iyz="0" izz="0.0001575"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/left_wrist_yaw_link.obj"/></geometry>
    </visual>
  </link>
  <link name="left_wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="8e-05" iyz="0" izz="8e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/left_wrist_pitch_link.obj"/></geometry>
    </visual>
  </link>
  <link name="left_hand_link">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.55"/>
      <inertia ixx="0.000953333333" ixy="0" ixz="0" iyy="0.000774583333" iyz="0" izz="0.000407916667"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/left_hand_link.obj"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="meshes/left_hand_link.obj"/></geometry>
    </collision>
  </link>
  <link name="right_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 -0.015 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00080625" ixy="0" ixz="0" iyy="0.0010125" iyz="0" izz="0.00080625"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/right_shoulder_pitch_link.obj"/></geometry>
    </visual>
  </link>
  <link name="right_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.00103583333" ixy="0" ixz="0" iyy="0.00103583333" iyz="0" izz="0.000898333333"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/right_shoulder_roll_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.08"/></geometry>
    </collision>
  </link>
  <link name="right_upper_arm_link">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.00614333333" ixy="0" ixz="0" iyy="0.00614333333" iyz="0" izz="0.00162"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/right_upper_arm_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.14"/></geometry>
    </collision>
  </link>
  <link name="right_forearm_link">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00372" ixy="0" ixz="0" iyy="0.00372" iyz="0" izz="0.00096"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/right_forearm_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.14"/></geometry>
    </collision>
  </link>
  <link name="right_wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.000125416667" ixy="0" ixz="0" iyy="0.000125416667" iyz="0" izz="0.0001575"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/right_wrist_yaw_link.obj"/></geometry>
    </visual>
  </link>
  <link name="right_wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="8e-05" iyz="0" izz="8e-05"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/right_wrist_pitch_link.obj"/></geometry>
    </visual>
  </link>
  <link name="right_hand_link">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.55"/>
      <inertia ixx="0.000953333333" ixy="0" ixz="0" iyy="0.000774583333" iyz="0" izz="0.000407916667"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/right_hand_link.obj"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="meshes/right_hand_link.obj"/></geometry>
    </collision>
  </link>
  <link name="neck_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00035" ixy="0" ixz="0" iyy="0.00035" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/neck_link.obj"/></geometry>
    </visual>
  </link>
  <link name="head_link">
    <inertial>
      <origin xyz="0.01 0 0.13" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0.015488" ixy="0" ixz="0" iyy="0.015488" iyz="0" izz="0.015488"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://dr02/meshes/head_link.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.01 0 0.13" rpy="0 0 0"/>
      <geometry><sphere radius="0.11"/></geometry>
    </collision>
  </link>
  <link name="jt128">
  </link>
  <link name="d435i_front">
  </link>
  <link name="d435i_rear">
  </link>
  <joint name="left_hip_pitch_joint" type="revolute">
    <parent link="pelvis"/>
    <child link="left_hip_pitch_link"/>
    <origin xyz="0 0.09 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="1.2" effort="250" velocity="12"/>
  </joint>
  <joint name="left_hip_roll_joint" type="revolute">
    <parent link="left_hip_pitch_link"/>
    <child link="left_hip_roll_link"/>
    <origin xyz="0 0.02 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="2" effort="200" velocity="12"/>
  </joint>
  <joint name="left_hip_yaw_joint" type="revolute">
    <parent link="left_hip_roll_link"/>
    <child link="left_thigh_link"/>
    <origin xyz="0 0 -0.085" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="120" velocity="14"/>
  </joint>
  <joint name="left_knee_joint" type="revolute">
    <parent link="left_thigh_link"/>
    <child link="left_shank_link"/>
    <origin xyz="0 0 -0.305" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.05" upper="2.6" effort="300" velocity="12"/>
  </joint>
  <joint name="left_ankle_pitch_joint" type="revolute">
    <parent link="left_shank_link"/>
    <child link="left_ankle_pitch_link"/>
    <origin xyz="0 0 -0.39" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.9" upper="0.6" effort="150" velocity="12"/>
  </joint>
  <joint name="left_ankle_roll_joint" type="revolute">
    <parent link="left_ankle_pitch_link"/>
    <child link="left_foot_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" effort="80" velocity="12"/>
  </joint>
  <joint name="right_hip_pitch_joint" type="revolute">
    <parent link="pelvis"/>
    <child link="right_hip_pitch_link"/>
    <origin xyz="0 -0.09 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="1.2" effort="250" velocity="12"/>
  </joint>
  <joint name="right_hip_roll_joint" type="revolute">
    <parent link="right_hip_pitch_link"/>
    <child link="right_hip_roll_link"/>
    <origin xyz="0 -0.02 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="0.4" effort="200" velocity="12"/>
  </joint>
  <joint name="right_hip_yaw_joint" type="revolute">
    <parent link="right_hip_roll_link"/>
    <child link="right_thigh_link"/>
    <origin xyz="0 0 -0.085" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="120" velocity="14"/>
  </joint>
  <joint name="right_knee_joint" type="revolute">
    <parent link="right_thigh_link"/>
    <child link="right_shank_link"/>
    <origin xyz="0 0 -0.305" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.05" upper="2.6" effort="300" velocity="12"/>
  </joint>
  <joint name="right_ankle_pitch_joint" type="revolute">
    <parent link="right_shank_link"/>
    <child link="right_ankle_pitch_link"/>
    <origin xyz="0 0 -0.39" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.9" upper="0.6" effort="150" velocity="12"/>
  </joint>
  <joint name="right_ankle_roll_joint" type="revolute">
    <parent link="right_ankle_pitch_link"/>
    <child link="right_foot_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" effort="80" velocity="12"/>
  </joint>
  <joint name="waist_yaw_joint" type="revolute">
    <parent link="pelvis"/>
    <child link="waist_yaw_link"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="150" velocity="12"/>
  </joint>
  <joint name="waist_roll_joint" type="revolute">
    <parent link="waist_yaw_link"/>
    <child link="waist_roll_link"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="150" velocity="12"/>
  </joint>
  <joint name="waist_pitch_joint" type="revolute">
    <parent link="waist_roll_link"/>
    <child link="torso_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.45" upper="0.9" effort="200" velocity="12"/>
  </joint>
  <joint name="left_shoulder_pitch_joint" type="revolute">
    <parent link="torso_link"/>
    <child link="left_shoulder_pitch_link"/>
    <origin xyz="0 0.2 0.38" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="1.5" effort="80" velocity="14"/>
  </joint>
  <joint name="left_shoulder_roll_joint" type="revolute">
    <parent link="left_shoulder_pitch_link"/>
    <child link="left_shoulder_roll_link"/>
    <origin xyz="0 0.03 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3" upper="2.8" effort="80" velocity="14"/>
  </joint>
  <joint name="left_shoulder_yaw_joint" type="revolute">
    <parent link="left_shoulder_roll_link"/>
    <child link="left_upper_arm_link"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="40" velocity="16"/>
  </joint>
  <joint name="left_elbow_joint" type="revolute">
    <parent link="left_upper_arm_link"/>
    <child link="left_forearm_link"/>
    <origin xyz="0 0 -0.24" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0.25" effort="60" velocity="16"/>
  </joint>
  <joint name="left_wrist_yaw_joint" type="revolute">
    <parent link="left_forearm_link"/>
    <child link="left_wrist_yaw_link"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="20" velocity="20"/>
  </joint>
  <joint name="left_wrist_pitch_joint" type="revolute">
    <parent link="left_wrist_yaw_link"/>
    <child link="left_wrist_pitch_link"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="20" velocity="20"/>
  </joint>
  <joint name="left_wrist_roll_joint" type="revolute">
    <parent link="left_wrist_pitch_link"/>
    <child link="left_hand_link"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" effort="20" velocity="20"/>
  </joint>
  <joint name="right_shoulder_pitch_joint" type="revolute">
    <parent link="torso_link"/>
    <child link="right_shoulder_pitch_link"/>
    <origin xyz="0 -0.2 0.38" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="1.5" effort="80" velocity="14"/>
  </joint>
  <joint name="right_shoulder_roll_joint" type="revolute">
    <parent link="right_shoulder_pitch_link"/>
    <child link="right_shoulder_roll_link"/>
    <origin xyz="0 -0.03 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.8" upper="0.3" effort="80" velocity="14"/>
  </joint>
  <joint name="right_shoulder_yaw_joint" type="revolute">
    <parent link="right_shoulder_roll_link"/>
    <child link="right_upper_arm_link"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="40" velocity="16"/>
  </joint>
  <joint name="right_elbow_joint" type="revolute">
    <parent link="right_upper_arm_link"/>
    <child link="right_forearm_link"/>
    <origin xyz="0 0 -0.24" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0.25" effort="60" velocity="16"/>
  </joint>
  <joint name="right_wrist_yaw_joint" type="revolute">
    <parent link="right_forearm_link"/>
    <child link="right_wrist_yaw_link"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="20" velocity="20"/>
  </joint>
  <joint name="right_wrist_pitch_joint" type="revolute">
    <parent link="right_wrist_yaw_link"/>
    <child link="right_wrist_pitch_link"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="20" velocity="20"/>
  </joint>
  <joint name="right_wrist_roll_joint" type="revolute">
    <parent link="right_wrist_pitch_link"/>
    <child link="right_hand_link"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" effort="20" velocity="20"/>
  </joint>
  <joint name="head_yaw_joint" type="revolute">
    <parent link="torso_link"/>
    <child link="neck_link"/>
    <origin xyz="0 0 0.46" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="6"/>
  </joint>
  <joint name="head_pitch_joint" type="revolute">
    <parent link="neck_link"/>
    <child link="head_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="0.6" effort="10" velocity="6"/>
  </joint>
  <joint name="jt128_mount" type="fixed">
    <parent link="head_link"/>
    <child link="jt128"/>
    <origin xyz="0.01 0 0.255" rpy="0 1.48352986 0"/>
  </joint>
  <joint name="d435i_front_mount" type="fixed">
    <parent link="torso_link"/>
    <child link="d435i_front"/>
    <origin xyz="0.125 0 0.3" rpy="0 1.04719755 0"/>
  </joint>
  <joint name="d435i_rear_mount" type="fixed">
    <parent link="torso_link"/>
    <child link="d435i_rear"/>
    <origin xyz="-0.125 0 0.3" rpy="0 1.04719755 3.14159265"/>
  </joint>
</robot>
