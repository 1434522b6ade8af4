<?xml version="1.0"?>
<!--
  space_robot_arm7: free-floating satellite + 7-DoF revolute manipulator
  (the free-floating setting of Egeland & Pettersen; vmpin bundled model).
  Frames: bus body frame at its geometric centre, arm along +z in the zero pose.
  Units: SI (m, kg, kg m^2, rad).
  All numbers are a scaled estimate written for vmpin, not a flight datasheet:
    - bus: solid box 1.6 x 1.4 x 1.2 m, 800 kg, Ixx = m(y^2+z^2)/12 etc.;
    - two solar arrays: solid plates 1.0 x 3.0 x 0.03 m, 20 kg each, fixed to the bus;
    - arm: shoulder roll/pitch/yaw, elbow pitch, wrist yaw/pitch/roll (S-R-S),
      links are solid cylinders along z, I_axial = m r^2/2, I_transverse = m(3r^2+L^2)/12,
      two 1.3-1.4 m CFRP booms, reach about 3.9 m from the bus top face.
  Pinocchio merges the fixed children (solar arrays, arm_base) into the bus inertia.
-->
<robot name="space_robot_arm7">
  <material name="bus_gold"><color rgba="0.85 0.68 0.25 1.0"/></material>
  <material name="panel_blue"><color rgba="0.10 0.15 0.45 1.0"/></material>
  <material name="boom_white"><color rgba="0.92 0.92 0.92 1.0"/></material>
  <material name="joint_gold"><color rgba="0.70 0.55 0.20 1.0"/></material>
  <material name="tool_blue"><color rgba="0.20 0.45 0.85 1.0"/></material>

  <!-- satellite bus: solid box 1.6 x 1.4 x 1.2 m, 800 kg -->
  <link name="bus">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="800.0"/>
      <inertia ixx="226.667" ixy="0" ixz="0" iyy="266.667" iyz="0" izz="301.333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="1.6 1.4 1.2"/></geometry>
      <material name="bus_gold"/>
    </visual>
  </link>

  <!-- solar arrays: plates 1.0 x 3.0 x 0.03 m, 20 kg, centres 2.3 m out along +-y -->
  <joint name="solar_array_left_joint" type="fixed">
    <parent link="bus"/>
    <child link="solar_array_left"/>
    <origin xyz="0 2.3 0" rpy="0 0 0"/>
  </joint>
  <link name="solar_array_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="20.0"/>
      <inertia ixx="15.0015" ixy="0" ixz="0" iyy="1.66817" iyz="0" izz="16.6667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="1.0 3.0 0.03"/></geometry>
      <material name="panel_blue"/>
    </visual>
  </link>
  <joint name="solar_array_right_joint" type="fixed">
    <parent link="bus"/>
    <child link="solar_array_right"/>
    <origin xyz="0 -2.3 0" rpy="0 0 0"/>
  </joint>
  <link name="solar_array_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="20.0"/>
      <inertia ixx="15.0015" ixy="0" ixz="0" iyy="1.66817" iyz="0" izz="16.6667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="1.0 3.0 0.03"/></geometry>
      <material name="panel_blue"/>
    </visual>
  </link>

  <!-- arm base on the top face: cylinder r 0.12 L 0.1, 10 kg -->
  <joint name="arm_base_joint" type="fixed">
    <parent link="bus"/>
    <child link="arm_base"/>
    <origin xyz="0.5 0 0.6" rpy="0 0 0"/>
  </joint>
  <link name="arm_base">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="10.0"/>
      <inertia ixx="0.0443333" ixy="0" ixz="0" iyy="0.0443333" iyz="0" izz="0.072"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.12" length="0.1"/></geometry>
      <material name="joint_gold"/>
    </visual>
  </link>

  <!-- 1: shoulder roll, cylinder r 0.08 L 0.25, 12 kg -->
  <joint name="shoulder_roll" type="revolute">
    <parent link="arm_base"/>
    <child link="shoulder_roll_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71" upper="4.71" effort="200" velocity="0.1"/>
  </joint>
  <link name="shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="12.0"/>
      <inertia ixx="0.0817" ixy="0" ixz="0" iyy="0.0817" iyz="0" izz="0.0384"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.25"/></geometry>
      <material name="joint_gold"/>
    </visual>
  </link>
  <!-- 2: shoulder pitch, cylinder r 0.08 L 0.2, 10 kg -->
  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder_roll_link"/>
    <child link="shoulder_pitch_link"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-4.71" upper="4.71" effort="200" velocity="0.1"/>
  </joint>
  <link name="shoulder_pitch_link">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="10.0"/>
      <inertia ixx="0.0493333" ixy="0" ixz="0" iyy="0.0493333" iyz="0" izz="0.032"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.2"/></geometry>
      <material name="joint_gold"/>
    </visual>
  </link>
  <!-- 3: shoulder yaw, cylinder r 0.06 L 1.4, 18 kg -->
  <joint name="shoulder_yaw" type="revolute">
    <parent link="shoulder_pitch_link"/>
    <child link="upper_boom"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71" upper="4.71" effort="200" velocity="0.1"/>
  </joint>
  <link name="upper_boom">
    <inertial>
      <origin xyz="0 0 0.7" rpy="0 0 0"/>
      <mass value="18.0"/>
      <inertia ixx="2.9562" ixy="0" ixz="0" iyy="2.9562" iyz="0" izz="0.0324"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.7" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="1.4"/></geometry>
      <material name="boom_white"/>
    </visual>
  </link>
  <!-- 4: elbow pitch, cylinder r 0.06 L 1.3, 16 kg -->
  <joint name="elbow_pitch" type="revolute">
    <parent link="upper_boom"/>
    <child link="lower_boom"/>
    <origin xyz="0 0 1.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-4.71" upper="4.71" effort="200" velocity="0.1"/>
  </joint>
  <link name="lower_boom">
    <inertial>
      <origin xyz="0 0 0.65" rpy="0 0 0"/>
      <mass value="16.0"/>
      <inertia ixx="2.26773" ixy="0" ixz="0" iyy="2.26773" iyz="0" izz="0.0288"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.65" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="1.3"/></geometry>
      <material name="boom_white"/>
    </visual>
  </link>
  <!-- 5: wrist yaw, cylinder r 0.06 L 0.2, 8 kg -->
  <joint name="wrist_yaw" type="revolute">
    <parent link="lower_boom"/>
    <child link="wrist_yaw_link"/>
    <origin xyz="0 0 1.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71" upper="4.71" effort="80" velocity="0.1"/>
  </joint>
  <link name="wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="8.0"/>
      <inertia ixx="0.0338667" ixy="0" ixz="0" iyy="0.0338667" iyz="0" izz="0.0144"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="joint_gold"/>
    </visual>
  </link>
  <!-- 6: wrist pitch, cylinder r 0.06 L 0.2, 7 kg -->
  <joint name="wrist_pitch" type="revolute">
    <parent link="wrist_yaw_link"/>
    <child link="wrist_pitch_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-4.71" upper="4.71" effort="80" velocity="0.1"/>
  </joint>
  <link name="wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="7.0"/>
      <inertia ixx="0.0296333" ixy="0" ixz="0" iyy="0.0296333" iyz="0" izz="0.0126"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="joint_gold"/>
    </visual>
  </link>
  <!-- 7: wrist roll, cylinder r 0.07 L 0.25, 9 kg -->
  <joint name="wrist_roll" type="revolute">
    <parent link="wrist_pitch_link"/>
    <child link="end_effector"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71" upper="4.71" effort="80" velocity="0.1"/>
  </joint>
  <link name="end_effector">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="9.0"/>
      <inertia ixx="0.0579" ixy="0" ixz="0" iyy="0.0579" iyz="0" izz="0.02205"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.25"/></geometry>
      <material name="tool_blue"/>
    </visual>
  </link>
</robot>
