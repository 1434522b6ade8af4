<?xml version="1.0"?>
<!-- The URDF that vmpin_arm_description/urdf/arm.urdf.xacro describes with forearm:=0.8,
     written out by hand for vmpin's xacro tests. -->
<robot name="xacro_arm_twin">
  <link name="hull">
    <inertial><origin xyz="0 0 0"/><mass value="20"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="2.5"/></inertial>
  </link>
  <link name="upper">
    <inertial><origin xyz="0.3 0 0"/><mass value="2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.06"/></inertial>
  </link>
  <link name="fore">
    <inertial><origin xyz="0.4 0 0"/><mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.05333333333333334" iyz="0" izz="0.05333333333333334"/></inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="hull"/><child link="upper"/><origin xyz="0.4 0 -0.2"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="fore"/><origin xyz="0.6 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
</robot>
