<?xml version="1.0"?>
<!-- A walking ROV leg: hip pitch, roll, yaw carried by point masses on their axes, then a thigh (a body). The roll is locked by its limits at 0.3 (lower = upper): a fixed joint, far from the lock at roll = -pi/2, so M is regular. -->
<robot name="locked_hip">
  <link name="torso"><inertial><origin xyz="0 0 0"/><mass value="30"/><inertia ixx="2" ixy="0" ixz="0" iyy="2.5" iyz="0" izz="1.3"/></inertial></link>
  <link name="hip_1"><inertial><origin xyz="0 0 0"/><mass value="0.7"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="hip_2"><inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="hip_3"><inertial><origin xyz="0 0 0"/><mass value="0.4"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="thigh"><inertial><origin xyz="0 0 -0.2"/><mass value="3"/><inertia ixx="0.0416" ixy="0" ixz="0" iyy="0.0416" iyz="0" izz="0.0032"/></inertial></link>
  <joint name="hip_pitch" type="revolute"><parent link="torso"/><child link="hip_1"/><origin xyz="0 -0.1 -0.4" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="2" effort="100" velocity="1"/></joint>
  <joint name="hip_roll" type="revolute"><parent link="hip_1"/><child link="hip_2"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="0.3" upper="0.3" effort="100" velocity="1"/></joint>
  <joint name="hip_yaw" type="revolute"><parent link="hip_2"/><child link="hip_3"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1.4" upper="1.4" effort="100" velocity="1"/></joint>
  <joint name="knee" type="revolute"><parent link="hip_3"/><child link="thigh"/><origin xyz="0 0 -0.05" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="0.4" effort="100" velocity="1"/></joint>
</robot>
