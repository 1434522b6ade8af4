<?xml version="1.0"?>
<!-- A 1 kg quadrotor frame with a 1e-4 kg rotor disc (radius 5 cm) on a continuous joint. (This file: the same robot in millimetres.) -->
<robot name="mm_drone_disc">
  <link name="frame"><inertial><origin xyz="0 0 0"/><mass value="1"/><inertia ixx="10000" ixy="0" ixz="0" iyy="10000" iyz="0" izz="18000"/></inertial></link>
  <link name="disc"><inertial><origin xyz="0 0 0"/><mass value="0.0001"/><inertia ixx="0.0625" ixy="0" ixz="0" iyy="0.0625" iyz="0" izz="0.125"/></inertial></link>
  <joint name="rotor" type="continuous"><parent link="frame"/><child link="disc"/><origin xyz="200 200 50" rpy="0 0 0"/><axis xyz="0 0 1"/><limit effort="100" velocity="1"/></joint>
</robot>
