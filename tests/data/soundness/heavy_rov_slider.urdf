<?xml version="1.0"?>
<!-- A 1e5 kg vehicle with a 0.1 kg slider on a prismatic joint of +-1e9 m (no usable limit): M is unbounded along it. -->
<robot name="heavy_rov_slider">
  <link name="hull"><inertial><origin xyz="0 0 0"/><mass value="100000"/><inertia ixx="341667" ixy="0" ixz="0" iyy="1.33333e+06" iyz="0" izz="1.40833e+06"/></inertial></link>
  <link name="slider"><inertial><origin xyz="0 0 0"/><mass value="0.1"/><inertia ixx="0.000166667" ixy="0" ixz="0" iyy="0.000166667" iyz="0" izz="0.000166667"/></inertial></link>
  <link name="tip"><inertial><origin xyz="0.05 0 0"/><mass value="0.05"/><inertia ixx="3.33333e-06" ixy="0" ixz="0" iyy="4.33333e-05" iyz="0" izz="4.33333e-05"/></inertial></link>
  <joint name="slide" type="prismatic"><parent link="hull"/><child link="slider"/><origin xyz="0 0 -2" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-1e+09" upper="1e+09" effort="100" velocity="1"/></joint>
  <joint name="tip_yaw" type="revolute"><parent link="slider"/><child link="tip"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="100" velocity="1"/></joint>
</robot>
