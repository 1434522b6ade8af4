<?xml version="1.0"?>
<!-- An ROV with a two-joint arm and a paddle on a massless link whose joint mimics the elbow
     (paddle = -0.5 elbow): Pinocchio's own M is singular (the paddle joint moves nothing), the
     reduced M of the independent coordinates is not. Written for vmpin's tests. -->
<robot name="mimic_massless_follower">
  <link name="hull"><inertial><origin xyz="0 0 0"/><mass value="60"/><inertia ixx="6.1" ixy="0" ixz="0" iyy="10.4" iyz="0" izz="12.2"/></inertial></link>
  <link name="l1"><inertial><origin xyz="0.2 0 0"/><mass value="2.5"/><inertia ixx="0.003" ixy="0" ixz="0" iyy="0.034" iyz="0" izz="0.034"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.15 0 0"/><mass value="1.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.012"/></inertial></link>
  <link name="paddle_mount"></link>
  <joint name="shoulder" type="revolute"><parent link="hull"/><child link="l1"/><origin xyz="0.6 0 -0.2"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="100" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.4 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="100" velocity="1"/></joint>
  <joint name="paddle" type="revolute"><parent link="l2"/><child link="paddle_mount"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/>
    <mimic joint="elbow" multiplier="-0.5" offset="0"/></joint>
</robot>
