<?xml version="1.0"?>
<!--
  uvms_rov_arm6: work-class ROV + 6-DoF heavy-duty hydraulic arm (vmpin bundled model).
  Frames: x forward, y port (left), z up. Units: SI (m, kg, kg m^2, rad).
  All numbers are a scaled estimate written for vmpin, not a manufacturer's data:
    - vehicle: solid box 2.4 x 1.6 x 1.4 m, 2000 kg, Ixx = m(y^2+z^2)/12 etc.,
      centre of mass 0.1 m below the geometric centre (heavy parts low, foam high);
    - arm links: solid cylinders along the link x axis,
      I_axial = m r^2 / 2, I_transverse = m (3 r^2 + L^2) / 12.
  Hydrostatics and added mass are NOT modelled (rigid-body inertia only).
  The arm is mounted at the front-bottom corner through a fixed joint;
  Pinocchio merges arm_mount into rov_body.
-->
<robot name="uvms_rov_arm6">
  <material name="rov_yellow"><color rgba="0.95 0.75 0.10 1.0"/></material>
  <material name="arm_grey"><color rgba="0.55 0.57 0.60 1.0"/></material>
  <material name="joint_black"><color rgba="0.12 0.12 0.12 1.0"/></material>
  <material name="tool_orange"><color rgba="0.95 0.45 0.10 1.0"/></material>

  <!-- vehicle: solid box 2.4 x 1.6 x 1.4 m, 2000 kg -->
  <link name="rov_body">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="2000.0"/>
      <inertia ixx="753.333" ixy="0" ixz="0" iyy="1286.667" iyz="0" izz="1386.667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="2.4 1.6 1.4"/></geometry>
      <material name="rov_yellow"/>
    </visual>
  </link>

  <!-- arm mounting bracket: solid box 0.3 x 0.3 x 0.15 m, 12 kg -->
  <joint name="arm_mount_joint" type="fixed">
    <parent link="rov_body"/>
    <child link="arm_mount"/>
    <origin xyz="1.2 0 -0.7" rpy="0 0 0"/>
  </joint>
  <link name="arm_mount">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="12.0"/>
      <inertia ixx="0.1125" ixy="0" ixz="0" iyy="0.1125" iyz="0" izz="0.18"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.3 0.15"/></geometry>
      <material name="joint_black"/>
    </visual>
  </link>

  <!-- 1: shoulder yaw (azimuth), cylinder r 0.09 L 0.2, 18 kg -->
  <joint name="shoulder_yaw" type="revolute">
    <parent link="arm_mount"/>
    <child link="shoulder_yaw_link"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="800" velocity="0.8"/>
  </joint>
  <link name="shoulder_yaw_link">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="18.0"/>
      <inertia ixx="0.0729" ixy="0" ixz="0" iyy="0.09645" iyz="0" izz="0.09645"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.09" length="0.2"/></geometry>
      <material name="joint_black"/>
    </visual>
  </link>

  <!-- 2: shoulder pitch, upper arm cylinder r 0.07 L 0.75, 15 kg -->
  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder_yaw_link"/>
    <child link="upper_arm"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.5" effort="1000" velocity="0.8"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.375 0 0" rpy="0 0 0"/>
      <mass value="15.0"/>
      <inertia ixx="0.03675" ixy="0" ixz="0" iyy="0.7215" iyz="0" izz="0.7215"/>
    </inertial>
    <visual>
      <origin xyz="0.375 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.07" length="0.75"/></geometry>
      <material name="arm_grey"/>
    </visual>
  </link>

  <!-- 3: elbow pitch, forearm cylinder r 0.06 L 0.6, 12 kg -->
  <joint name="elbow_pitch" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.75 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0.5" effort="700" velocity="0.9"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.3 0 0" rpy="0 0 0"/>
      <mass value="12.0"/>
      <inertia ixx="0.0216" ixy="0" ixz="0" iyy="0.3708" iyz="0" izz="0.3708"/>
    </inertial>
    <visual>
      <origin xyz="0.3 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.6"/></geometry>
      <material name="arm_grey"/>
    </visual>
  </link>

  <!-- 4: wrist roll, cylinder r 0.055 L 0.15, 7 kg -->
  <joint name="wrist_roll" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_roll_link"/>
    <origin xyz="0.6 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="200" velocity="1.2"/>
  </joint>
  <link name="wrist_roll_link">
    <inertial>
      <origin xyz="0.075 0 0" rpy="0 0 0"/>
      <mass value="7.0"/>
      <inertia ixx="0.0105875" ixy="0" ixz="0" iyy="0.0184188" iyz="0" izz="0.0184188"/>
    </inertial>
    <visual>
      <origin xyz="0.075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.15"/></geometry>
      <material name="joint_black"/>
    </visual>
  </link>

  <!-- 5: wrist pitch, cylinder r 0.05 L 0.15, 6 kg -->
  <joint name="wrist_pitch" type="revolute">
    <parent link="wrist_roll_link"/>
    <child link="wrist_pitch_link"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="250" velocity="1.2"/>
  </joint>
  <link name="wrist_pitch_link">
    <inertial>
      <origin xyz="0.075 0 0" rpy="0 0 0"/>
      <mass value="6.0"/>
      <inertia ixx="0.0075" ixy="0" ixz="0" iyy="0.015" iyz="0" izz="0.015"/>
    </inertial>
    <visual>
      <origin xyz="0.075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.15"/></geometry>
      <material name="arm_grey"/>
    </visual>
  </link>

  <!-- 6: tool roll, gripper cylinder r 0.045 L 0.2, 5 kg -->
  <joint name="tool_roll" type="revolute">
    <parent link="wrist_pitch_link"/>
    <child link="gripper"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="100" velocity="1.5"/>
  </joint>
  <link name="gripper">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.0050625" ixy="0" ixz="0" iyy="0.0191979" iyz="0" izz="0.0191979"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.2"/></geometry>
      <material name="tool_orange"/>
    </visual>
  </link>
</robot>
