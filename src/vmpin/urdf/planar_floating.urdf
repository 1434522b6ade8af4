<?xml version="1.0"?>
<!--
  planar_floating: a test vehicle whose chain contains non-Euclidean joints
  (vmpin bundled model). Not a real machine: it exists to exercise joints whose
  configuration space is not R^n inside the chain, in addition to the free-flyer root
  that vmpin adds.
    vehicle =[planar]=> deck_carriage =[revolute]=> mast =[revolute]=> boom
            =[floating]=> free_tool =[revolute]=> tool_tip
  The planar joint models a carriage sliding and turning on the vehicle deck
  (x, y, yaw in the deck plane). URDF defines the plane by its normal (axis); Pinocchio
  ignores the axis and always uses the xy plane of the joint frame (JointModelPlanar),
  so the axis here is 0 0 1 to keep both readings identical.
  The floating joint models a tethered tool whose 6-DoF pose relative to the boom is free
  (JointModelFreeFlyer inside the chain).
  Units: SI. Inertias: solid box Ixx = m(y^2+z^2)/12 etc.; solid cylinder
  I_axial = m r^2/2, I_transverse = m(3r^2+L^2)/12. The free_tool inertia is given in a
  rotated frame (rpy of its inertial origin) so that the model has a non-diagonal body
  inertia in its link frame.
-->
<robot name="planar_floating">
  <material name="hull_grey"><color rgba="0.45 0.50 0.55 1.0"/></material>
  <material name="carriage_green"><color rgba="0.20 0.65 0.30 1.0"/></material>
  <material name="mast_white"><color rgba="0.92 0.92 0.92 1.0"/></material>
  <material name="tool_orange"><color rgba="0.95 0.45 0.10 1.0"/></material>
  <material name="tip_black"><color rgba="0.12 0.12 0.12 1.0"/></material>

  <!-- vehicle: solid box 1.0 x 0.6 x 0.3 m, 40 kg, CoM 0.05 m below the centre -->
  <link name="vehicle">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="40.0"/>
      <inertia ixx="1.5" ixy="0" ixz="0" iyy="3.63333" iyz="0" izz="4.53333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="1.0 0.6 0.3"/></geometry>
      <material name="hull_grey"/>
    </visual>
  </link>

  <!-- planar: carriage on the deck (x, y, yaw); solid box 0.3 x 0.3 x 0.05 m, 4 kg -->
  <joint name="deck_planar" type="planar">
    <parent link="vehicle"/>
    <child link="deck_carriage"/>
    <origin xyz="0 0 0.175" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="deck_carriage">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0308333" ixy="0" ixz="0" iyy="0.0308333" iyz="0" izz="0.06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.3 0.05"/></geometry>
      <material name="carriage_green"/>
    </visual>
  </link>

  <!-- revolute: mast pitch; cylinder r 0.03 L 0.5 along z, 2 kg -->
  <joint name="mast_pitch" type="revolute">
    <parent link="deck_carriage"/>
    <child link="mast"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="50" velocity="1.0"/>
  </joint>
  <link name="mast">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.0421167" ixy="0" ixz="0" iyy="0.0421167" iyz="0" izz="0.0009"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.5"/></geometry>
      <material name="mast_white"/>
    </visual>
  </link>

  <!-- revolute: boom pitch; cylinder r 0.025 L 0.4 along x, 1.5 kg -->
  <joint name="boom_pitch" type="revolute">
    <parent link="mast"/>
    <child link="boom"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="30" velocity="1.0"/>
  </joint>
  <link name="boom">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.00046875" ixy="0" ixz="0" iyy="0.0202344" iyz="0" izz="0.0202344"/>
    </inertial>
    <visual>
      <origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.4"/></geometry>
      <material name="mast_white"/>
    </visual>
  </link>

  <!-- floating: tethered tool; solid box 0.12 x 0.08 x 0.06 m, 1 kg,
       principal axes rotated by rpy (0.3, 0, 0.2) w.r.t. the link frame -->
  <joint name="tool_float" type="floating">
    <parent link="boom"/>
    <child link="free_tool"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
  </joint>
  <link name="free_tool">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0.3 0 0.2"/>
      <mass value="1.0"/>
      <inertia ixx="0.000833333" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.00173333"/>
    </inertial>
    <visual>
      <origin xyz="0.06 0 0" rpy="0.3 0 0.2"/>
      <geometry><box size="0.12 0.08 0.06"/></geometry>
      <material name="tool_orange"/>
    </visual>
  </link>

  <!-- revolute: tip roll; cylinder r 0.015 L 0.1 along x, 0.3 kg -->
  <joint name="tip_roll" type="revolute">
    <parent link="free_tool"/>
    <child link="tool_tip"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="5" velocity="3.0"/>
  </joint>
  <link name="tool_tip">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="3.375e-05" ixy="0" ixz="0" iyy="0.000266875" iyz="0" izz="0.000266875"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.1"/></geometry>
      <material name="tip_black"/>
    </visual>
  </link>
</robot>
