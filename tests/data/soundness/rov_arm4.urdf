<?xml version="1.0"?>
<!-- A small work-class ROV (120 kg) with a 4-joint arm mounted below its bow; written for
     the soundness tests of issue 10. Inertias are solid boxes and cylinders. -->
<robot name="rov_arm4">
  <link name="hull">
    <inertial><origin xyz="0.02 0 0.05"/><mass value="120"/>
      <inertia ixx="9.1" ixy="0.2" ixz="-0.4" iyy="14.6" iyz="0.1" izz="17.3"/></inertial>
  </link>
  <link name="turret">
    <inertial><origin xyz="0 0 -0.05"/><mass value="3.2"/>
      <inertia ixx="0.011" ixy="0" ixz="0" iyy="0.011" iyz="0" izz="0.008"/></inertial>
  </link>
  <link name="upper_arm">
    <inertial><origin xyz="0.22 0 0"/><mass value="4.1"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.071" iyz="0" izz="0.071"/></inertial>
  </link>
  <link name="forearm">
    <inertial><origin xyz="0.18 0.01 0"/><mass value="2.6"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.031" iyz="0" izz="0.030"/></inertial>
  </link>
  <link name="wrist">
    <inertial><origin xyz="0.05 0 0.01"/><mass value="1.1"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.0012"/></inertial>
  </link>
  <joint name="shoulder_yaw" type="revolute"><parent link="hull"/><child link="turret"/>
    <origin xyz="0.75 0 -0.3"/><axis xyz="0 0 1"/><limit lower="-2.6" upper="2.6" effort="200" velocity="1"/></joint>
  <joint name="shoulder_pitch" type="revolute"><parent link="turret"/><child link="upper_arm"/>
    <origin xyz="0 0 -0.12"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.9" effort="200" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper_arm"/><child link="forearm"/>
    <origin xyz="0.45 0 0"/><axis xyz="0 1 0"/><limit lower="-2.8" upper="2.8" effort="100" velocity="1"/></joint>
  <joint name="wrist_roll" type="continuous"><parent link="forearm"/><child link="wrist"/>
    <origin xyz="0.36 0 0"/><axis xyz="1 0 0"/><limit effort="50" velocity="2"/></joint>
</robot>
