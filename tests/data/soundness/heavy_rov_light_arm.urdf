<?xml version="1.0"?>
<!-- A 1e5 kg vehicle carrying a three-joint arm of 0.1 kg links (mass ratio 1e-6): a vehicle must not hide its arm's equations. -->
<robot name="heavy_rov_light_arm">
  <link name="hull"><inertial><origin xyz="0.1 0 0.2"/><mass value="100000"/><inertia ixx="341667" ixy="0" ixz="0" iyy="1.33333e+06" iyz="0" izz="1.40833e+06"/></inertial></link>
  <link name="a1"><inertial><origin xyz="0 0 0.05"/><mass value="0.1"/><inertia ixx="9.08333e-05" ixy="0" ixz="0" iyy="9.08333e-05" iyz="0" izz="1.5e-05"/></inertial></link>
  <link name="a2"><inertial><origin xyz="0.1 0 0"/><mass value="0.1"/><inertia ixx="6.66667e-06" ixy="0" ixz="0" iyy="0.000336667" iyz="0" izz="0.000336667"/></inertial></link>
  <link name="a3"><inertial><origin xyz="0.08 0 0"/><mass value="0.1"/><inertia ixx="6.66667e-06" ixy="0" ixz="0" iyy="0.000216667" iyz="0" izz="0.000216667"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="hull"/><child link="a1"/><origin xyz="6 0 -1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="100" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="a1"/><child link="a2"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="100" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="a2"/><child link="a3"/><origin xyz="0.2 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" effort="100" velocity="1"/></joint>
</robot>
