<?xml version="1.0"?>
<!-- A small ROV arm whose links are point masses at their joints' origins; the last one, on the wrist joint's axis, moves no inertia when the wrist turns: the wrist's row of M is zero (its equation 0 = 0, computed as round-off). -->
<robot name="point_mass_wrist">
  <link name="hull"><inertial><origin xyz="0 0 0"/><mass value="2.5"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/></inertial></link>
  <link name="upper"><inertial><origin xyz="0 0 0"/><mass value="0.187"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="fore"><inertial><origin xyz="0 0 0"/><mass value="0.207"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="hand"><inertial><origin xyz="0 0 0"/><mass value="0.081"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="hull"/><child link="upper"/><origin xyz="0.1 0 0.07" rpy="0 1.570796325 -1.570796325"/><axis xyz="0 0 1"/><limit lower="-1.57" upper="1.57" effort="10" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.14679 0 0" rpy="0 3.141592653 1.570796325"/><axis xyz="0 0 1"/><limit lower="-1.57" upper="1.57" effort="10" velocity="1"/></joint>
  <joint name="wrist" type="revolute"><parent link="fore"/><child link="hand"/><origin xyz="0.17751 0 0" rpy="3.141592653 0 1.570796325"/><axis xyz="0 0 1"/><limit lower="-1.57" upper="1.57" effort="10" velocity="1"/></joint>
</robot>
