<?xml version="1.0"?>
<!-- A 1 kg quadrotor frame with a 1e-4 kg rotor disc (radius 5 cm) on a continuous joint. -->
<robot name="drone_disc">
  <link name="frame"><inertial><origin xyz="0 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.018"/></inertial></link>
  <link name="disc"><inertial><origin xyz="0 0 0"/><mass value="0.0001"/><inertia ixx="6.25e-08" ixy="0" ixz="0" iyy="6.25e-08" iyz="0" izz="1.25e-07"/></inertial></link>
  <joint name="rotor" type="continuous"><parent link="frame"/><child link="disc"/><origin xyz="0.2 0.2 0.05" rpy="0 0 0"/><axis xyz="0 0 1"/><limit effort="100" velocity="1"/></joint>
</robot>
