<?xml version="1.0"?>
<!-- An ROV with a two-joint arm whose gripper fingers have no inertial (massless leaves): M is singular along the finger joints; massless=lock removes them. -->
<robot name="massless_fingers">
  <link name="hull"><inertial><origin xyz="0 0 0"/><mass value="90"/><inertia ixx="12.3" ixy="0" ixz="0" iyy="21.675" iyz="0" izz="24.375"/></inertial></link>
  <link name="l1"><inertial><origin xyz="0.25 0 0"/><mass value="4"/><inertia ixx="0.00426667" ixy="0" ixz="0" iyy="0.0854667" iyz="0" izz="0.0854667"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.2 0 0"/><mass value="2"/><inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.0272667" iyz="0" izz="0.0272667"/></inertial></link>
  <link name="finger_left"></link>
  <link name="finger_right"></link>
  <joint name="shoulder" type="revolute"><parent link="hull"/><child link="l1"/><origin xyz="0.8 0 -0.3" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="100" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" effort="100" velocity="1"/></joint>
  <joint name="finger_left_joint" type="revolute"><parent link="l2"/><child link="finger_left"/><origin xyz="0.4 0.02 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="0" upper="0.8" effort="100" velocity="1"/></joint>
  <joint name="finger_right_joint" type="revolute"><parent link="l2"/><child link="finger_right"/><origin xyz="0.4 -0.02 0" rpy="0 0 0"/><axis xyz="0 0 -1"/><limit lower="0" upper="0.8" effort="100" velocity="1"/></joint>
</robot>
