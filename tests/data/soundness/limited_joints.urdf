<?xml version="1.0"?>
<!-- A 40 kg vehicle with a revolute limited to [1, 1.3] rad and a 2 kg carriage on a prismatic rail of [0, 5000] m. -->
<robot name="limited_joints">
  <link name="body"><inertial><origin xyz="0 0 0"/><mass value="40"/><inertia ixx="2.96667" ixy="0" ixz="0" iyy="5.63333" iyz="0" izz="6.93333"/></inertial></link>
  <link name="flap"><inertial><origin xyz="0.3 0 0"/><mass value="1.5"/><inertia ixx="0.000625" ixy="0" ixz="0" iyy="0.0453125" iyz="0" izz="0.0453125"/></inertial></link>
  <link name="carriage"><inertial><origin xyz="0 0 0"/><mass value="2"/><inertia ixx="0.0216667" ixy="0" ixz="0" iyy="0.0216667" iyz="0" izz="0.03"/></inertial></link>
  <joint name="flap_hinge" type="revolute"><parent link="body"/><child link="flap"/><origin xyz="0.6 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="1" upper="1.3" effort="100" velocity="1"/></joint>
  <joint name="rail" type="prismatic"><parent link="body"/><child link="carriage"/><origin xyz="0 0.5 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="5000" effort="100" velocity="1"/></joint>
</robot>
