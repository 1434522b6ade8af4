<?xml version="1.0"?>
<robot name="bad">
  <link name="vehicle"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="50"/><inertia ixx="5" ixy="0" ixz="0" iyy="6" iyz="0" izz="7"/></inertial></link>
  <link name="arm_1"><inertial><origin xyz="0 0 0.2" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="arm_2"><inertial><origin xyz="0 0 0.2" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j1" type="revolute"><origin xyz="0 0 0.1" rpy="0 0 0"/><parent link="vehicle"/><child link="arm_1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="-5" velocity="1"/></joint>
  <joint name="j2" type="revolute"><origin xyz="0 0 0.1" rpy="0 0 0"/><parent link="arm_1"/><child link="arm_2"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="10" velocity="2"/></joint>
</robot>
