<?xml version="1.0"?>
<!-- A small work-class ROV (120 kg) with a 4-joint arm mounted below its bow; written for
     the soundness tests of issue 10. Inertias are solid boxes and cylinders. (This file: the same robot in millimetres.) -->
<robot name="mm_rov_arm4">
  <link name="hull">
    <inertial><origin xyz="20 0 50"/><mass value="120"/>
      <inertia ixx="9100000" ixy="200000" ixz="-400000" iyy="14600000" iyz="100000" izz="17300000"/></inertial>
  </link>
  <link name="turret">
    <inertial><origin xyz="0 0 -50"/><mass value="3.2"/>
      <inertia ixx="11000" ixy="0" ixz="0" iyy="11000" iyz="0" izz="8000"/></inertial>
  </link>
  <link name="upper_arm">
    <inertial><origin xyz="220 0 0"/><mass value="4.1"/>
      <inertia ixx="6000" ixy="0" ixz="0" iyy="71000" iyz="0" izz="71000"/></inertial>
  </link>
  <link name="forearm">
    <inertial><origin xyz="180 10 0"/><mass value="2.6"/>
      <inertia ixx="3000" ixy="0" ixz="0" iyy="31000" iyz="0" izz="30000"/></inertial>
  </link>
  <link name="wrist">
    <inertial><origin xyz="50 0 10"/><mass value="1.1"/>
      <inertia ixx="1500" ixy="0" ixz="0" iyy="1200" iyz="0" izz="1200"/></inertial>
  </link>
  <joint name="shoulder_yaw" type="revolute"><parent link="hull"/><child link="turret"/>
    <origin xyz="750 0 -300"/><axis xyz="0 0 1"/><limit lower="-2.6" upper="2.6" effort="200" velocity="1"/></joint>
  <joint name="shoulder_pitch" type="revolute"><parent link="turret"/><child link="upper_arm"/>
    <origin xyz="0 0 -120"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.9" effort="200" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper_arm"/><child link="forearm"/>
    <origin xyz="450 0 0"/><axis xyz="0 1 0"/><limit lower="-2.8" upper="2.8" effort="100" velocity="1"/></joint>
  <joint name="wrist_roll" type="continuous"><parent link="forearm"/><child link="wrist"/>
    <origin xyz="360 0 0"/><axis xyz="1 0 0"/><limit effort="50" velocity="2"/></joint>
</robot>
