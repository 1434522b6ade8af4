<?xml version="1.0"?>
<!-- Nothing here has mass: there are no dynamics to check. -->
<robot name="no_mass">
  <link name="frame"></link>
  <link name="arm"></link>
  <joint name="j1" type="revolute"><parent link="frame"/><child link="arm"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="100" velocity="1"/></joint>
</robot>
