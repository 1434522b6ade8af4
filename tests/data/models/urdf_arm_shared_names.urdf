<?xml version="1.0"?>
<!-- An arm as some vendors write it (example-robot-data's z1 and so100 do): a joint and a link
     share a name ('gripper'), and the root link is 'base_link'. Written for vmpin's tests. -->
<robot name="urdf_arm_shared_names">
  <link name="base_link">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <link name="link1">
    <inertial><origin xyz="0 0 0.1"/><mass value="0.4"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0004"/></inertial>
  </link>
  <link name="gripper">
    <inertial><origin xyz="0.03 0 0"/><mass value="0.1"/><inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/><child link="link1"/><origin xyz="0 0 0.05"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="5" velocity="2"/>
  </joint>
  <joint name="gripper" type="revolute">
    <parent link="link1"/><child link="gripper"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="2" velocity="2"/>
  </joint>
</robot>
