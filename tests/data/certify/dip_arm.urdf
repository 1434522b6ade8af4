<?xml version="1.0"?>
<!-- lambda_min(M) with a sharp dip: a nearly massless first link (1e-6 of the second) and a
     near point mass at the end of the second, so the arm is close to singular only where it is
     straight: lambda_min falls from 8.7e-4 to 2.0e-4 within 0.1 rad of elbow 0 (below 3e-4 only for
     the elbow within 0.04 rad, of a 0.9 rad range); the tool joint has narrow limits
     (0.01 rad). The certificate must contain the dip's minimum (tests/test_certify.py). -->
<robot name="dip_arm">
  <link name="hull">
    <inertial><mass value="40"/><inertia ixx="1.2" ixy="0" ixz="0" iyy="2.1" iyz="0" izz="2.5"/></inertial>
  </link>
  <link name="a1">
    <inertial><origin xyz="0.25 0 0"/><mass value="0.000002"/>
      <inertia ixx="1e-10" ixy="0" ixz="0" iyy="1e-10" iyz="0" izz="1e-10"/></inertial>
  </link>
  <link name="a2">
    <inertial><origin xyz="0.3 0 0"/><mass value="2"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  </link>
  <link name="tool">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.3"/>
      <inertia ixx="2e-4" ixy="0" ixz="0" iyy="2e-4" iyz="0" izz="2e-4"/></inertial>
  </link>
  <joint name="shoulder" type="revolute"><parent link="hull"/><child link="a1"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" effort="100" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="a1"/><child link="a2"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-0.4" upper="0.5" effort="50" velocity="1"/></joint>
  <joint name="tool_pitch" type="revolute"><parent link="a2"/><child link="tool"/>
    <origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit lower="0.70" upper="0.71" effort="10" velocity="1"/></joint>
</robot>
