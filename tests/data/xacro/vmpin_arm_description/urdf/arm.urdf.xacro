<?xml version="1.0"?>
<!-- A two-rod arm on a hull for vmpin's xacro tests (hand-written): the rod macro comes from
     $(find vmpin_arm_description), the forearm length from <xacro:arg name="forearm">. -->
<robot name="xacro_arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="forearm" default="0.5"/>
  <xacro:property name="forearm" value="$(arg forearm)"/>
  <xacro:include filename="$(find vmpin_arm_description)/urdf/link.xacro"/>
  <link name="hull">
    <inertial><origin xyz="0 0 0"/><mass value="20"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="2.5"/></inertial>
  </link>
  <xacro:rod name="upper" m="2" l="0.6"/>
  <xacro:rod name="fore" m="1" l="${forearm}"/>
  <joint name="shoulder" type="revolute">
    <parent link="hull"/><child link="upper"/><origin xyz="0.4 0 -0.2"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="fore"/><origin xyz="0.6 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
</robot>
