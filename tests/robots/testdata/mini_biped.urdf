<?xml version="1.0"?>
<!-- a small biped for loader tests, written for this project -->
<robot name="mini_biped">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="4.0"/>
      <inertia ixx="0.06" ixy="0" ixz="0" iyy="0.0433333333" iyz="0" izz="0.0433333333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><mesh filename="meshes/unit_cube.obj" scale="0.2 0.3 0.3"/></geometry>
    </collision>
    <visual>
      <geometry><mesh filename="package://testdata/meshes/unit_cube.obj" scale="0.2 0.3 0.3"/></geometry>
    </visual>
  </link>
  <link name="battery">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.00104166667" ixy="0" ixz="0" iyy="0.00104166667" iyz="0" izz="0.00166666667"/>
    </inertial>
  </link>
  <link name="imu"/>
  <joint name="battery_mount" type="fixed">
    <parent link="base_link"/>
    <child link="battery"/>
    <origin xyz="-0.05 0 0.1" rpy="0 0 0"/>
  </joint>
  <joint name="imu_mount" type="fixed">
    <parent link="base_link"/>
    <child link="imu"/>
    <origin xyz="0 0 0.15" rpy="0 0.3 0"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0.06"/>
      <mass value="0.8"/>
      <inertia ixx="0.00133333333" ixy="0" ixz="0" iyy="0.00133333333" iyz="0" izz="0.00133333333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.06"/>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
    </collision>
  </link>
  <joint name="neck" type="continuous">
    <parent link="base_link"/>
    <child link="head"/>
    <origin xyz="0 0 0.22" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="60" velocity="10"/>
  </joint>
  <link name="l_thigh">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="1.2"/>
      <inertia ixx="0.00612" ixy="0" ixz="0" iyy="0.00612" iyz="0" izz="0.00072"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.12"/>
      <geometry><cylinder radius="0.03" length="0.18"/></geometry>
    </collision>
  </link>
  <link name="l_shin">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="0.9"/>
      <inertia ixx="0.0045075" ixy="0" ixz="0" iyy="0.0045075" iyz="0" izz="0.000375"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.12"/>
      <geometry><cylinder radius="0.025" length="0.18"/></geometry>
    </collision>
  </link>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.02 0 -0.02"/>
      <mass value="0.4"/>
      <inertia ixx="0.000243333333" ixy="0" ixz="0" iyy="0.000883333333" iyz="0" izz="0.00106666667"/>
    </inertial>
    <collision>
      <origin xyz="0.02 0 -0.03"/>
      <geometry><box size="0.16 0.08 0.03"/></geometry>
    </collision>
  </link>
  <joint name="l_hip" type="revolute">
    <parent link="base_link"/>
    <child link="l_thigh"/>
    <origin xyz="0 0.08 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="60" velocity="10"/>
  </joint>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/>
    <child link="l_shin"/>
    <origin xyz="0 0 -0.24" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.2" effort="60" velocity="10"/>
  </joint>
  <joint name="l_ankle" type="revolute">
    <parent link="l_shin"/>
    <child link="l_foot"/>
    <origin xyz="0 0 -0.24" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="60" velocity="10"/>
  </joint>
  <link name="r_thigh">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="1.2"/>
      <inertia ixx="0.00612" ixy="0" ixz="0" iyy="0.00612" iyz="0" izz="0.00072"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.12"/>
      <geometry><cylinder radius="0.03" length="0.18"/></geometry>
    </collision>
  </link>
  <link name="r_shin">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="0.9"/>
      <inertia ixx="0.0045075" ixy="0" ixz="0" iyy="0.0045075" iyz="0" izz="0.000375"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.12"/>
      <geometry><cylinder radius="0.025" length="0.18"/></geometry>
    </collision>
  </link>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.02 0 -0.02"/>
      <mass value="0.4"/>
      <inertia ixx="0.000243333333" ixy="0" ixz="0" iyy="0.000883333333" iyz="0" izz="0.00106666667"/>
    </inertial>
    <collision>
      <origin xyz="0.02 0 -0.03"/>
      <geometry><box size="0.16 0.08 0.03"/></geometry>
    </collision>
  </link>
  <joint name="r_hip" type="revolute">
    <parent link="base_link"/>
    <child link="r_thigh"/>
    <origin xyz="0 -0.08 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="60" velocity="10"/>
  </joint>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/>
    <child link="r_shin"/>
    <origin xyz="0 0 -0.24" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.2" effort="60" velocity="10"/>
  </joint>
  <joint name="r_ankle" type="revolute">
    <parent link="r_shin"/>
    <child link="r_foot"/>
    <origin xyz="0 0 -0.24" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="60" velocity="10"/>
  </joint>
</robot>
