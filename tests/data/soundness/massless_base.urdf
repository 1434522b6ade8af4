<?xml version="1.0"?>
<!-- A carrier frame without an inertial (mass 0) holding a two-link arm: the frame's six velocities and the first joint can cancel each other, M is singular. -->
<robot name="massless_base">
  <link name="frame"></link>
  <link name="l1"><inertial><origin xyz="0.2 0 0"/><mass value="2"/><inertia ixx="0.000833333" ixy="0" ixz="0" iyy="0.0270833" iyz="0" izz="0.0270833"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.15 0 0"/><mass value="1"/><inertia ixx="0.000266667" ixy="0" ixz="0" iyy="0.00763333" iyz="0" izz="0.00763333"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="frame"/><child link="l1"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="100" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.4 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="100" velocity="1"/></joint>
</robot>
