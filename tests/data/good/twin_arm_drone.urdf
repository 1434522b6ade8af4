<?xml version="1.0"?>
<!-- Small fuzzing seed: a branching tree. Drone body (2 kg) with two 2-DoF arms
     (point-like links with small inertias) and a massless sensor frame. -->
<robot name="twin_arm_drone">
  <link name="body">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.02" iyz="0" izz="0.035"/>
    </inertial>
    <visual><geometry><cylinder radius="0.25" length="0.08"/></geometry></visual>
  </link>
  <link name="camera"/>
  <link name="left_1">
    <inertial><origin xyz="0 0.1 0"/><mass value="0.2"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.00005" iyz="0" izz="0.0002"/></inertial>
  </link>
  <link name="left_2">
    <inertial><origin xyz="0 0.1 0"/><mass value="0.15"/>
      <inertia ixx="0.00015" ixy="0" ixz="0" iyy="0.00004" iyz="0" izz="0.00015"/></inertial>
  </link>
  <link name="right_1">
    <inertial><origin xyz="0 -0.1 0"/><mass value="0.2"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.00005" iyz="0" izz="0.0002"/></inertial>
  </link>
  <link name="right_2">
    <inertial><origin xyz="0 -0.1 0"/><mass value="0.15"/>
      <inertia ixx="0.00015" ixy="0" ixz="0" iyy="0.00004" iyz="0" izz="0.00015"/></inertial>
  </link>
  <joint name="camera_mount" type="fixed">
    <origin xyz="0.2 0 -0.05" rpy="0 0.5 0"/>
    <parent link="body"/><child link="camera"/>
  </joint>
  <joint name="left_shoulder" type="revolute">
    <origin xyz="0 0.25 -0.05" rpy="0 0 0"/>
    <parent link="body"/><child link="left_1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.57" upper="1.57" effort="5" velocity="3"/>
  </joint>
  <joint name="left_elbow" type="revolute">
    <origin xyz="0 0.2 0" rpy="0 0 0"/>
    <parent link="left_1"/><child link="left_2"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2" upper="2" effort="3" velocity="3"/>
  </joint>
  <joint name="right_shoulder" type="revolute">
    <origin xyz="0 -0.25 -0.05" rpy="0 0 0"/>
    <parent link="body"/><child link="right_1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.57" upper="1.57" effort="5" velocity="3"/>
  </joint>
  <joint name="right_elbow" type="continuous">
    <origin xyz="0 -0.2 0" rpy="0 0 0"/>
    <parent link="right_1"/><child link="right_2"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
