<?xml version="1.0"?>
<!-- A link macro for vmpin's xacro tests (hand-written): a rod of mass m and length l along x. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="rod" params="name m l">
    <link name="${name}">
      <inertial>
        <origin xyz="${l/2} 0 0"/>
        <mass value="${m}"/>
        <inertia ixx="0.001" ixy="0" ixz="0" iyy="${m*l*l/12}" iyz="0" izz="${m*l*l/12}"/>
      </inertial>
    </link>
  </xacro:macro>
</robot>
