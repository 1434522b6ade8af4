<?xml version="1.0"?>
<robot name="bad">
  <link name="a"><inertial><origin xyz="0 0 0.2" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="b"><inertial><origin xyz="0 0 0.2" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="c"><inertial><origin xyz="0 0 0.2" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="ja" type="revolute"><origin xyz="0 0 0.1" rpy="0 0 0"/><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" effort="10" velocity="2"/></joint>
  <joint name="jb" type="revolute"><origin xyz="0 0 0.1" rpy="0 0 0"/><parent link="b"/><child link="c"/><axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" effort="10" velocity="2"/></joint>
  <joint name="jc" type="revolute"><origin xyz="0 0 0.1" rpy="0 0 0"/><parent link="c"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" effort="10" velocity="2"/></joint>
</robot>
