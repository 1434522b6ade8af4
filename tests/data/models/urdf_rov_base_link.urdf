<?xml version="1.0"?>
<!-- A BlueROV2-like vehicle as ROS packages write it: the hull is 'base_link' (the ROS norm, so
     an arm's own 'base_link' clashes with it), a fixed mount link for the arm, and a fixed
     camera. Mass and inertia after von Benzon et al. (2022), BlueROV2 Heavy. Written for vmpin's tests. -->
<robot name="urdf_rov_base_link">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.01"/><mass value="13.5"/><inertia ixx="0.26" ixy="0" ixz="0" iyy="0.23" iyz="0" izz="0.37"/></inertial>
  </link>
  <link name="arm_mount"/>
  <link name="camera_link">
    <inertial><mass value="0.1"/><inertia ixx="0.00002" ixy="0" ixz="0" iyy="0.00002" iyz="0" izz="0.00002"/></inertial>
  </link>
  <joint name="arm_mount_joint" type="fixed">
    <parent link="base_link"/><child link="arm_mount"/><origin xyz="0.22 0 -0.12" rpy="3.14159265358979 0 0"/>
  </joint>
  <joint name="camera_joint" type="fixed">
    <parent link="base_link"/><child link="camera_link"/><origin xyz="0.2 0 0.05"/>
  </joint>
</robot>
