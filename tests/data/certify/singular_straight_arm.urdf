<?xml version="1.0"?>
<!-- M singular where the arm is straight: a massless first link and a point mass at the end of
     the second (both joints about z): with the elbow at 0 the shoulder and elbow rates can move
     the point mass along the same line only, so one combination of them moves nothing. The
     elbow's limits contain 0: no certificate may give d1_lower > 0 (tests/test_certify.py). -->
<robot name="singular_straight_arm">
  <link name="hull">
    <inertial><mass value="40"/><inertia ixx="1.2" ixy="0" ixz="0" iyy="2.1" iyz="0" izz="2.5"/></inertial>
  </link>
  <link name="a1">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="a2">
    <inertial><origin xyz="0.3 0 0"/><mass value="2"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="shoulder" type="revolute"><parent link="hull"/><child link="a1"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" effort="100" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="a1"/><child link="a2"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-0.3" upper="0.7" effort="50" velocity="1"/></joint>
</robot>
