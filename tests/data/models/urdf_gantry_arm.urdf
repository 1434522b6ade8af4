<?xml version="1.0"?>
<!-- A fixed-base gantry arm: a limited rail (prismatic), then a shoulder and an elbow. Loaded with
     root="fixed" its coordinates are the rail and the two joints: no vehicle. Written for vmpin's tests. -->
<robot name="urdf_gantry_arm">
  <link name="world"/>
  <link name="carriage">
    <inertial><mass value="5.0"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial>
  </link>
  <link name="link1">
    <inertial><origin xyz="0 0 -0.2"/><mass value="2.0"/><inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.002"/></inertial>
  </link>
  <link name="link2">
    <inertial><origin xyz="0 0 -0.15"/><mass value="1.0"/><inertia ixx="0.008" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="rail" type="prismatic">
    <parent link="world"/><child link="carriage"/><axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="1.5" effort="100" velocity="1"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="carriage"/><child link="link1"/><origin xyz="0 0 -0.1"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="link1"/><child link="link2"/><origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="1"/>
  </joint>
</robot>
