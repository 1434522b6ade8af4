<?xml version="1.0"?>
<!-- A small ROV with a three-joint arm, symmetric about its x-z plane: a pitching loop stays a
     pitching loop (roll = yaw = 0), so the vehicle's ZYX pitch passes exactly through +-pi/2.
     Written for vmpin's simulation tests; every inertia is a solid box or cylinder about its
     centre of mass (box a x b x c: Ixx = m(b^2+c^2)/12 ...; cylinder r, L along x:
     Ixx = m r^2/2, Iyy = Izz = m(3r^2+L^2)/12). -->
<robot name="loop_rov">
  <link name="hull">
    <!-- box 1.2 x 0.8 x 0.5 m, 150 kg -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="150"/>
      <inertia ixx="11.125" ixy="0" ixz="0" iyy="21.125" iyz="0" izz="26.0"/>
    </inertial>
    <visual><geometry><box size="1.2 0.8 0.5"/></geometry></visual>
  </link>
  <link name="mount">
    <!-- box 0.1 x 0.1 x 0.1 m, 2 kg -->
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.003333" ixy="0" ixz="0" iyy="0.003333" iyz="0" izz="0.003333"/>
    </inertial>
  </link>
  <joint name="mount_joint" type="fixed">
    <parent link="hull"/>
    <child link="mount"/>
    <origin xyz="0.65 0 -0.25" rpy="0 0 0"/>
  </joint>
  <link name="upper_arm">
    <!-- cylinder r 0.04, L 0.5 along x, 5 kg -->
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.106167" iyz="0" izz="0.106167"/>
    </inertial>
    <visual><origin xyz="0.25 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.04" length="0.5"/></geometry></visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="mount"/>
    <child link="upper_arm"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="200" velocity="2"/>
  </joint>
  <link name="forearm">
    <!-- cylinder r 0.03, L 0.4 along x, 3 kg -->
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.00135" ixy="0" ixz="0" iyy="0.040675" iyz="0" izz="0.040675"/>
    </inertial>
    <visual><origin xyz="0.2 0 0" rpy="0 1.5708 0"/><geometry><cylinder radius="0.03" length="0.4"/></geometry></visual>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="2"/>
  </joint>
  <link name="gripper">
    <!-- cube 0.1 m, 1 kg, centred on the wrist axis -->
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001667" ixy="0" ixz="0" iyy="0.001667" iyz="0" izz="0.001667"/>
    </inertial>
    <visual><origin xyz="0.05 0 0" rpy="0 0 0"/><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
  </link>
  <joint name="wrist" type="continuous">
    <parent link="forearm"/>
    <child link="gripper"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
</robot>
