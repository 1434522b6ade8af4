<?xml version="1.0"?>
<robot name="bad">
  <link name="vehicle"/>
  <link name="arm_1"/>
  <joint name="j1" type="revolute"><origin xyz="0 0 0.1" rpy="0 0 0"/><parent link="vehicle"/><child link="arm_1"/><axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" effort="10" velocity="2"/></joint>
</robot>
