<?xml version="1.0"?>
<!-- A 2-joint arm on a box vehicle (solid box 0.8 x 0.5 x 0.4 m, 60 kg): shoulder yaw, elbow
     pitch, solid cylinders. For the certificate of d1 and d2 (tests/test_certify.py). -->
<robot name="arm2_vehicle">
  <link name="hull">
    <inertial><mass value="60"/><inertia ixx="2.05" ixy="0" ixz="0" iyy="4.0" iyz="0" izz="4.45"/></inertial>
  </link>
  <link name="upper">
    <inertial><origin xyz="0.2 0 0" rpy="0 1.5708 0"/><mass value="3"/>
      <inertia ixx="0.0415" ixy="0" ixz="0" iyy="0.0415" iyz="0" izz="0.0024"/></inertial>
  </link>
  <link name="fore">
    <inertial><origin xyz="0.15 0 0" rpy="0 1.5708 0"/><mass value="1.5"/>
      <inertia ixx="0.0118" ixy="0" ixz="0" iyy="0.0118" iyz="0" izz="0.0007"/></inertial>
  </link>
  <joint name="shoulder" type="revolute"><parent link="hull"/><child link="upper"/>
    <origin xyz="0.4 0 -0.2"/><axis xyz="0 0 1"/><limit lower="-2.5" upper="2.5" effort="100" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 1 0"/><limit lower="-2.0" upper="2.0" effort="50" velocity="1"/></joint>
</robot>
