<?xml version="1.0"?>
<!-- An ROV arm with a gimbal wrist (revolutes Z, X, Y through one point, massless links between
     them) whose middle joint is geared to the shoulder: wrist_x = 1.2 shoulder (a URDF <mimic>).
     The wrist's Z and Y axes align at wrist_x = +-pi/2, reached at shoulder = +-pi/2.4 (+-1.309 rad,
     inside the shoulder's +-1.5): the reduced M loses rank there. Written for vmpin's tests. -->
<robot name="mimic_gimbal">
  <link name="hull"><inertial><origin xyz="0 0 0"/><mass value="80"/><inertia ixx="9.9" ixy="0" ixz="0" iyy="16.3" iyz="0" izz="19.7"/></inertial></link>
  <link name="upper"><inertial><origin xyz="0.2 0 0"/><mass value="3"/><inertia ixx="0.0018" ixy="0" ixz="0" iyy="0.0409" iyz="0" izz="0.0409"/></inertial></link>
  <link name="g1"></link>
  <link name="g2"></link>
  <link name="hand"><inertial><origin xyz="0.06 0 0"/><mass value="1.2"/><inertia ixx="0.00128" ixy="0" ixz="0" iyy="0.00208" iyz="0" izz="0.00208"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="hull"/><child link="upper"/><origin xyz="0.7 0 -0.2"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="100" velocity="1"/></joint>
  <joint name="wrist_z" type="revolute"><parent link="upper"/><child link="g1"/><origin xyz="0.4 0 0"/><axis xyz="0 0 1"/><limit lower="-3.1" upper="3.1" effort="100" velocity="1"/></joint>
  <joint name="wrist_x" type="revolute"><parent link="g1"/><child link="g2"/><origin xyz="0 0 0"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="100" velocity="1"/>
    <mimic joint="shoulder" multiplier="1.2" offset="0"/></joint>
  <joint name="wrist_y" type="revolute"><parent link="g2"/><child link="hand"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3.1" upper="3.1" effort="100" velocity="1"/></joint>
</robot>
