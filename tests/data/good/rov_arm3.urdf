<?xml version="1.0"?>
<!-- Small fuzzing seed: box vehicle (solid box 1.0 x 0.6 x 0.5 m, 120 kg) and a
     3-DoF arm of solid cylinders (revolute, prismatic, continuous) plus a fixed tool. -->
<robot name="rov_arm3">
  <material name="yellow"><color rgba="0.9 0.7 0.1 1"/></material>
  <link name="vehicle">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="120"/>
      <inertia ixx="6.1" ixy="0" ixz="0" iyy="12.5" iyz="0" izz="13.6"/>
    </inertial>
    <visual><geometry><box size="1.0 0.6 0.5"/></geometry><material name="yellow"/></visual>
    <collision><geometry><box size="1.0 0.6 0.5"/></geometry></collision>
  </link>
  <link name="arm_1">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.032" ixy="0" ixz="0" iyy="0.032" iyz="0" izz="0.005"/>
    </inertial>
    <visual><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.05" length="0.3"/></geometry></visual>
  </link>
  <link name="arm_2">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 1.5708 0"/>
      <mass value="3"/>
      <inertia ixx="0.042" ixy="0" ixz="0" iyy="0.042" iyz="0" izz="0.0024"/>
    </inertial>
    <visual><origin xyz="0.2 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.4"/></geometry></visual>
  </link>
  <link name="arm_3">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.0056" iyz="0" izz="0.0056"/>
    </inertial>
    <visual><geometry><sphere radius="0.05"/></geometry></visual>
  </link>
  <link name="tool">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <origin xyz="0.5 0 -0.25" rpy="0 0 0"/>
    <parent link="vehicle"/><child link="arm_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="200" velocity="1.5"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <joint name="slide" type="prismatic">
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <parent link="arm_1"/><child link="arm_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.3" effort="300" velocity="0.2"/>
  </joint>
  <joint name="wrist" type="continuous">
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <parent link="arm_2"/><child link="arm_3"/>
    <axis xyz="1 0 0"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <parent link="arm_3"/><child link="tool"/>
  </joint>
</robot>
