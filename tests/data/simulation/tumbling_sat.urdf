<?xml version="1.0"?>
<!-- A free-flying satellite with one solar array and a three-joint arm (an extendable boom, a
     shoulder and a continuous wrist), deliberately without symmetry: the bus's centre of mass
     is off its box centre and its inertia has products, the array sits on one side. Written for
     vmpin's simulation tests. Inertias: solid boxes and cylinders about their centres of mass
     (the bus's products of inertia are an estimate of an unbalanced payload, kept well inside
     positive definiteness and the triangle inequality). -->
<robot name="tumbling_sat">
  <link name="bus">
    <!-- box 1.0 x 0.8 x 0.6 m, 300 kg: Ixx = 25, Iyy = 34, Izz = 41, plus products -->
    <inertial>
      <origin xyz="0.05 -0.02 0.01" rpy="0 0 0"/>
      <mass value="300"/>
      <inertia ixx="25.0" ixy="0.8" ixz="-0.5" iyy="34.0" iyz="0.3" izz="41.0"/>
    </inertial>
    <visual><geometry><box size="1.0 0.8 0.6"/></geometry></visual>
  </link>
  <link name="array">
    <!-- plate 0.8 x 2.0 x 0.03 m, 12 kg, centred 1.5 m out along +y -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="4.0009" ixy="0" ixz="0" iyy="0.6409" iyz="0" izz="4.64"/>
    </inertial>
    <visual><geometry><box size="0.8 2.0 0.03"/></geometry></visual>
  </link>
  <joint name="array_joint" type="fixed">
    <parent link="bus"/>
    <child link="array"/>
    <origin xyz="0 1.5 0" rpy="0 0 0"/>
  </joint>
  <link name="boom">
    <!-- cylinder r 0.05, L 0.6 along z, 6 kg -->
    <inertial>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.18375" ixy="0" ixz="0" iyy="0.18375" iyz="0" izz="0.0075"/>
    </inertial>
    <visual><origin xyz="0 0 0.3" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.6"/></geometry></visual>
  </link>
  <joint name="boom_extend" type="prismatic">
    <parent link="bus"/>
    <child link="boom"/>
    <origin xyz="0.3 -0.2 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.5" effort="100" velocity="0.2"/>
  </joint>
  <link name="upper">
    <!-- cylinder r 0.04, L 0.7 along x, 5 kg -->
    <inertial>
      <origin xyz="0.35 0 0" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.206167" iyz="0" izz="0.206167"/>
    </inertial>
    <visual><origin xyz="0.35 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.7"/></geometry></visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="boom"/>
    <child link="upper"/>
    <origin xyz="0 0 0.6" rpy="0 0 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="1"/>
  </joint>
  <link name="tool">
    <!-- box 0.15 x 0.1 x 0.05 m, 1.5 kg, centre 0.1 m off the wrist axis -->
    <inertial>
      <origin xyz="0.05 0.1 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0015625" ixy="0" ixz="0" iyy="0.003125" iyz="0" izz="0.0040625"/>
    </inertial>
    <visual><origin xyz="0.05 0.1 0" rpy="0 0 0"/><geometry><box size="0.15 0.1 0.05"/></geometry></visual>
  </link>
  <joint name="wrist" type="continuous">
    <parent link="upper"/>
    <child link="tool"/>
    <origin xyz="0.7 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
</robot>
