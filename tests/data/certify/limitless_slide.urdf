<?xml version="1.0"?>
<!-- A prismatic joint whose limits are a placeholder for none (+-1e9 m): M grows along it, so no
     finite d2 exists and the certifier must say so and certify nothing. -->
<robot name="limitless_slide">
  <link name="hull"><inertial><mass value="40"/><inertia ixx="1.2" ixy="0" ixz="0" iyy="2.1" iyz="0" izz="2.5"/></inertial></link>
  <link name="a1"><inertial><origin xyz="0.2 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial></link>
  <link name="a2"><inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="hull"/><child link="a1"/><origin xyz="0.4 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="boom" type="prismatic"><parent link="a1"/><child link="a2"/><origin xyz="0.4 0 0"/><axis xyz="1 0 0"/><limit lower="-1e9" upper="1e9" effort="10" velocity="1"/></joint>
</robot>
