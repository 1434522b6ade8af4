<?xml version="1.0"?>
<!-- A small ROV with a four-joint arm whose elbow is geared to the shoulder (elbow = 2 shoulder
     + 0.1: a URDF <mimic>), and a gripper whose second finger mirrors the first. The system has
     6 + 3 + 1 degrees of freedom, not 6 + 6. Written for vmpin's tests. -->
<robot name="urdf_mimic_elbow">
  <link name="hull">
    <inertial><origin xyz="0 0 0.02"/><mass value="14.0"/><inertia ixx="0.30" ixy="0" ixz="0" iyy="0.26" iyz="0" izz="0.40"/></inertial>
  </link>
  <link name="turret">
    <inertial><origin xyz="0 0 -0.03"/><mass value="0.8"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0008"/></inertial>
  </link>
  <link name="upper_arm">
    <inertial><origin xyz="0.12 0 0"/><mass value="0.6"/><inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial>
  </link>
  <link name="forearm">
    <inertial><origin xyz="0.10 0 0"/><mass value="0.4"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0015"/></inertial>
  </link>
  <link name="wrist">
    <inertial><origin xyz="0.02 0 0"/><mass value="0.2"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <link name="finger_left">
    <inertial><origin xyz="0.03 0 0"/><mass value="0.05"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00002" iyz="0" izz="0.00002"/></inertial>
  </link>
  <link name="finger_right">
    <inertial><origin xyz="0.03 0 0"/><mass value="0.05"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00002" iyz="0" izz="0.00002"/></inertial>
  </link>
  <joint name="turret_joint" type="revolute">
    <parent link="hull"/><child link="turret"/><origin xyz="0.2 0 -0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="10" velocity="1"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/><child link="upper_arm"/><origin xyz="0 0 -0.06"/><axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/><origin xyz="0.25 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
    <mimic joint="shoulder" multiplier="2" offset="0.1"/>
  </joint>
  <joint name="wrist_roll" type="continuous">
    <parent link="forearm"/><child link="wrist"/><origin xyz="0.2 0 0"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="wrist"/><child link="finger_left"/><origin xyz="0.04 0.01 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.03" effort="5" velocity="0.1"/>
  </joint>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="wrist"/><child link="finger_right"/><origin xyz="0.04 -0.01 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.03" upper="0" effort="5" velocity="0.1"/>
    <mimic joint="finger_left_joint" multiplier="-1"/>
  </joint>
</robot>
