<?xml version="1.0"?>
<!-- arm2_vehicle.urdf in millimetres (lengths x 1000, inertias in kg mm^2): the certified
     unit-free constants (certify(..., scaled=True)) must agree (tests/test_certify.py). -->
<robot name="arm2_vehicle_mm">
  <link name="hull">
    <inertial><mass value="60"/><inertia ixx="2.05e6" ixy="0" ixz="0" iyy="4.0e6" iyz="0" izz="4.45e6"/></inertial>
  </link>
  <link name="upper">
    <inertial><origin xyz="200 0 0" rpy="0 1.5708 0"/><mass value="3"/>
      <inertia ixx="41500" ixy="0" ixz="0" iyy="41500" iyz="0" izz="2400"/></inertial>
  </link>
  <link name="fore">
    <inertial><origin xyz="150 0 0" rpy="0 1.5708 0"/><mass value="1.5"/>
      <inertia ixx="11800" ixy="0" ixz="0" iyy="11800" iyz="0" izz="700"/></inertial>
  </link>
  <joint name="shoulder" type="revolute"><parent link="hull"/><child link="upper"/>
    <origin xyz="400 0 -200"/><axis xyz="0 0 1"/><limit lower="-2.5" upper="2.5" effort="100" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="400 0 0"/><axis xyz="0 1 0"/><limit lower="-2.0" upper="2.0" effort="50" velocity="1"/></joint>
</robot>
