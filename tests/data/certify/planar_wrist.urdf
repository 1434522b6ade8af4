<?xml version="1.0"?>
<!-- A planar joint inside the chain (three coordinates, a motion subspace that varies): the
     certifier encloses revolute and prismatic joints only and must refuse it with the reason. -->
<robot name="planar_wrist">
  <link name="hull"><inertial><mass value="40"/><inertia ixx="1.2" ixy="0" ixz="0" iyy="2.1" iyz="0" izz="2.5"/></inertial></link>
  <link name="a1"><inertial><origin xyz="0.2 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial></link>
  <link name="a2"><inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="hull"/><child link="a1"/><origin xyz="0.4 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="table" type="planar"><parent link="a1"/><child link="a2"/><origin xyz="0.4 0 0"/><axis xyz="0 0 1"/></joint>
</robot>
