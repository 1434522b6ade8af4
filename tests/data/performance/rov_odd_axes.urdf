<?xml version="1.0"?>
<!-- A small ROV with a 5-joint arm whose axes are not along x, y or z: revolute, continuous
     and prismatic joints about unit axes in odd directions, joint frames rotated by rpy
     (kinds: Pinocchio's RevoluteUnaligned, RevoluteUnboundedUnaligned, PrismaticUnaligned). -->
<robot name="rov_odd_axes">
  <link name="hull">
    <inertial><origin xyz="0.02 -0.01 0.05" rpy="0.1 0 0.2"/><mass value="95.0"/>
      <inertia ixx="6.1" ixy="0.2" ixz="-0.1" iyy="9.4" iyz="0.05" izz="8.7"/></inertial>
  </link>
  <link name="shoulder">
    <inertial><origin xyz="0 0 0.06"/><mass value="2.1"/>
      <inertia ixx="0.011" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.006"/></inertial>
  </link>
  <link name="upper">
    <inertial><origin xyz="0.15 0 0" rpy="0 0.3 0"/><mass value="1.6"/>
      <inertia ixx="0.002" ixy="0.0001" ixz="0" iyy="0.014" iyz="0" izz="0.014"/></inertial>
  </link>
  <link name="slider">
    <inertial><origin xyz="0.05 0.01 0"/><mass value="0.8"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.003" iyz="0.0002" izz="0.003"/></inertial>
  </link>
  <link name="wrist">
    <inertial><origin xyz="0 0.03 0"/><mass value="0.5"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0006"/></inertial>
  </link>
  <link name="tool">
    <inertial><origin xyz="0 0 0.04"/><mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="j_shoulder" type="revolute">
    <parent link="hull"/><child link="shoulder"/>
    <origin xyz="0.4 0.1 -0.2" rpy="0.3 -0.2 0.5"/><axis xyz="0.267 0.535 0.802"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="2"/>
  </joint>
  <joint name="j_upper" type="continuous">
    <parent link="shoulder"/><child link="upper"/>
    <origin xyz="0 0 0.12" rpy="0 0.4 0"/><axis xyz="0.6 0 -0.8"/>
  </joint>
  <joint name="j_slide" type="prismatic">
    <parent link="upper"/><child link="slider"/>
    <origin xyz="0.3 0 0" rpy="0 0 0.25"/><axis xyz="0.8 0.6 0"/>
    <limit lower="-0.1" upper="0.2" effort="30" velocity="0.5"/>
  </joint>
  <joint name="j_wrist" type="revolute">
    <parent link="slider"/><child link="wrist"/>
    <origin xyz="0.1 0 0" rpy="1.0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="3"/>
  </joint>
  <joint name="j_tool" type="continuous">
    <parent link="wrist"/><child link="tool"/>
    <origin xyz="0 0.06 0" rpy="0 0 -0.7"/><axis xyz="0 0 1"/>
  </joint>
</robot>
