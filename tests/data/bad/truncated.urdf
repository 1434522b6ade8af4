<?xml version="1.0"?>
<robot name="bad">
  <link name="vehicle"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="50"/><inertia ixx="5" ixy="0" ixz="0" iyy="6" iyz="0" izz="7"/></inertial></link>
  <link name="arm_1"><inertial><origin xyz="0 0 0.2" rpy="0 0 0"/><mass value="1"/><inertia ixx="0