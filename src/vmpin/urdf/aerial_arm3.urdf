<?xml version="1.0"?>
<!--
  aerial_arm3: quadrotor + 3-DoF light manipulator hanging below it (vmpin bundled model).
  Frames: x forward, y left, z up; the arm hangs along -z in the zero pose.
  Units: SI (m, kg, kg m^2, rad).
  All numbers are a scaled estimate written for vmpin (a 450 mm class quadrotor with
  servo-driven arm links of a few hundred grams), not a datasheet:
    - hub (frame, battery, electronics): solid box 0.2 x 0.2 x 0.08 m, 1.2 kg;
    - four motors: solid cylinders r 0.02 L 0.03 m, 0.075 kg, at (+-0.17, +-0.17, 0.05),
      fixed to the hub (Pinocchio merges them into the hub inertia);
      boom and propeller masses are neglected (visual only);
    - arm links: solid cylinders along z, I_axial = m r^2/2, I_transverse = m(3r^2+L^2)/12.
-->
<robot name="aerial_arm3">
  <material name="hub_black"><color rgba="0.15 0.15 0.15 1.0"/></material>
  <material name="boom_red"><color rgba="0.80 0.15 0.15 1.0"/></material>
  <material name="prop_grey"><color rgba="0.70 0.70 0.75 0.6"/></material>
  <material name="servo_blue"><color rgba="0.15 0.35 0.80 1.0"/></material>
  <material name="link_white"><color rgba="0.92 0.92 0.92 1.0"/></material>

  <!-- hub: solid box 0.2 x 0.2 x 0.08 m, 1.2 kg -->
  <link name="quadrotor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00464" ixy="0" ixz="0" iyy="0.00464" iyz="0" izz="0.008"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.08"/></geometry>
      <material name="hub_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0.7853981633974483"/>
      <geometry><box size="0.50 0.02 0.015"/></geometry>
      <material name="boom_red"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 -0.7853981633974483"/>
      <geometry><box size="0.50 0.02 0.015"/></geometry>
      <material name="boom_red"/>
    </visual>
  </link>

  <!-- motors: solid cylinders r 0.02 L 0.03 m, 0.075 kg each -->
  <joint name="motor_front_left_joint" type="fixed">
    <parent link="quadrotor"/>
    <child link="motor_front_left"/>
    <origin xyz="0.17 0.17 0.05" rpy="0 0 0"/>
  </joint>
  <link name="motor_front_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.075"/>
      <inertia ixx="1.3125e-05" ixy="0" ixz="0" iyy="1.3125e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.03"/></geometry>
      <material name="hub_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.11" length="0.004"/></geometry>
      <material name="prop_grey"/>
    </visual>
  </link>
  <joint name="motor_front_right_joint" type="fixed">
    <parent link="quadrotor"/>
    <child link="motor_front_right"/>
    <origin xyz="0.17 -0.17 0.05" rpy="0 0 0"/>
  </joint>
  <link name="motor_front_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.075"/>
      <inertia ixx="1.3125e-05" ixy="0" ixz="0" iyy="1.3125e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.03"/></geometry>
      <material name="hub_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.11" length="0.004"/></geometry>
      <material name="prop_grey"/>
    </visual>
  </link>
  <joint name="motor_rear_left_joint" type="fixed">
    <parent link="quadrotor"/>
    <child link="motor_rear_left"/>
    <origin xyz="-0.17 0.17 0.05" rpy="0 0 0"/>
  </joint>
  <link name="motor_rear_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.075"/>
      <inertia ixx="1.3125e-05" ixy="0" ixz="0" iyy="1.3125e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.03"/></geometry>
      <material name="hub_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.11" length="0.004"/></geometry>
      <material name="prop_grey"/>
    </visual>
  </link>
  <joint name="motor_rear_right_joint" type="fixed">
    <parent link="quadrotor"/>
    <child link="motor_rear_right"/>
    <origin xyz="-0.17 -0.17 0.05" rpy="0 0 0"/>
  </joint>
  <link name="motor_rear_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.075"/>
      <inertia ixx="1.3125e-05" ixy="0" ixz="0" iyy="1.3125e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.03"/></geometry>
      <material name="hub_black"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.11" length="0.004"/></geometry>
      <material name="prop_grey"/>
    </visual>
  </link>

  <!-- arm mount plate under the hub: solid box 0.06 x 0.06 x 0.02 m, 0.05 kg -->
  <joint name="arm_mount_joint" type="fixed">
    <parent link="quadrotor"/>
    <child link="arm_mount"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
  </joint>
  <link name="arm_mount">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.66667e-05" ixy="0" ixz="0" iyy="1.66667e-05" iyz="0" izz="3e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.02"/></geometry>
      <material name="hub_black"/>
    </visual>
  </link>

  <!-- 1: arm yaw, servo cylinder r 0.02 L 0.06, 0.3 kg -->
  <joint name="arm_yaw" type="revolute">
    <parent link="arm_mount"/>
    <child link="yaw_link"/>
    <origin xyz="0 0 -0.01" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="4.0" velocity="4.0"/>
  </joint>
  <link name="yaw_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00012" ixy="0" ixz="0" iyy="0.00012" iyz="0" izz="6e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.06"/></geometry>
      <material name="servo_blue"/>
    </visual>
  </link>

  <!-- 2: shoulder pitch, cylinder r 0.015 L 0.22, 0.25 kg -->
  <joint name="shoulder_pitch" type="revolute">
    <parent link="yaw_link"/>
    <child link="upper_link"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.9" upper="1.9" effort="4.0" velocity="4.0"/>
  </joint>
  <link name="upper_link">
    <inertial>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0010224" ixy="0" ixz="0" iyy="0.0010224" iyz="0" izz="2.8125e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.22"/></geometry>
      <material name="link_white"/>
    </visual>
  </link>

  <!-- 3: elbow pitch, cylinder r 0.015 L 0.18, 0.2 kg (includes a small gripper) -->
  <joint name="elbow_pitch" type="revolute">
    <parent link="upper_link"/>
    <child link="lower_link"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="2.4" effort="2.5" velocity="4.0"/>
  </joint>
  <link name="lower_link">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00055125" ixy="0" ixz="0" iyy="0.00055125" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.18"/></geometry>
      <material name="link_white"/>
    </visual>
  </link>
</robot>
