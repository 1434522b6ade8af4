<?xml version="1.0"?>
<!-- A 20 kg vehicle whose arm ends in a 1e-9 kg link (with its own small inertia): light, not massless. -->
<robot name="feather_link">
  <link name="body"><inertial><origin xyz="0 0 0"/><mass value="20"/><inertia ixx="0.866667" ixy="0" ixz="0" iyy="1.33333" iyz="0" izz="1.66667"/></inertial></link>
  <link name="arm"><inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="0.000266667" ixy="0" ixz="0" iyy="0.0134667" iyz="0" izz="0.0134667"/></inertial></link>
  <link name="feather"><inertial><origin xyz="0.05 0 0"/><mass value="1e-09"/><inertia ixx="6.66667e-14" ixy="0" ixz="0" iyy="8.66667e-13" iyz="0" izz="8.66667e-13"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="body"/><child link="arm"/><origin xyz="0.4 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="100" velocity="1"/></joint>
  <joint name="tip" type="revolute"><parent link="arm"/><child link="feather"/><origin xyz="0.4 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="100" velocity="1"/></joint>
</robot>
