<?xml version="1.0"?>
<robot name="bad">
  <material name="red"><color rgba="1 0 0 1"/></material>
</robot>
