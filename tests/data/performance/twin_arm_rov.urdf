<?xml version="1.0"?>
<!-- An ROV carrying two 3-joint arms and a pan unit: a tree, so entries of M and C between
     branches are structurally zero. Arm B is mounted upside down (rpy pi about x). -->
<robot name="twin_arm_rov">
  <link name="body">
    <inertial><origin xyz="0 0 0.1"/><mass value="140.0"/>
      <inertia ixx="11.0" ixy="0.3" ixz="0" iyy="16.0" iyz="0" izz="14.0"/></inertial>
  </link>
  <link name="a1"><inertial><origin xyz="0 0 0.05"/><mass value="1.5"/>
    <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.002"/></inertial></link>
  <link name="a2"><inertial><origin xyz="0.12 0 0"/><mass value="1.1"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.006"/></inertial></link>
  <link name="a3"><inertial><origin xyz="0.1 0 0"/><mass value="0.7"/>
    <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial></link>
  <link name="b1"><inertial><origin xyz="0 0 0.05"/><mass value="1.5"/>
    <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.002"/></inertial></link>
  <link name="b2"><inertial><origin xyz="0.12 0 0"/><mass value="1.1"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.006"/></inertial></link>
  <link name="b3"><inertial><origin xyz="0.1 0 0"/><mass value="0.7"/>
    <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial></link>
  <link name="camera"><inertial><origin xyz="0.03 0 0"/><mass value="0.9"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="a_yaw" type="revolute"><parent link="body"/><child link="a1"/>
    <origin xyz="0.5 0.25 -0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="20" velocity="2"/></joint>
  <joint name="a_pitch" type="revolute"><parent link="a1"/><child link="a2"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="20" velocity="2"/></joint>
  <joint name="a_elbow" type="revolute"><parent link="a2"/><child link="a3"/>
    <origin xyz="0.24 0 0"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" effort="20" velocity="2"/></joint>
  <joint name="b_yaw" type="revolute"><parent link="body"/><child link="b1"/>
    <origin xyz="0.5 -0.25 -0.1" rpy="3.14159265 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="20" velocity="2"/></joint>
  <joint name="b_pitch" type="revolute"><parent link="b1"/><child link="b2"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="20" velocity="2"/></joint>
  <joint name="b_elbow" type="revolute"><parent link="b2"/><child link="b3"/>
    <origin xyz="0.24 0 0"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" effort="20" velocity="2"/></joint>
  <joint name="pan" type="continuous"><parent link="body"/><child link="camera"/>
    <origin xyz="0.6 0 0.2"/><axis xyz="0 0 1"/></joint>
</robot>
