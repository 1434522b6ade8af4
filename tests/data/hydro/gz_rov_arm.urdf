<?xml version="1.0"?>
<!-- vmpin test model (hand-written for vmpin): gz-sim Hydrodynamics on the hull and the arm link, with a default current, and the Buoyancy system (volumes from the collision shapes) -->
<robot name="gz_rov_arm">
  <material name="yellow"><color rgba="0.95 0.75 0.1 1"/></material>
  <link name="base_link">
    <inertial><origin xyz="0 0 0"/><mass value="30"/>
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="2.0" iyz="0" izz="2.2"/></inertial>
    <visual><geometry><box size="0.8 0.5 0.4"/></geometry><material name="yellow"/></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.6 0.4 0.12"/></geometry></collision>
  </link>
  <joint name="arm_yaw" type="revolute">
    <parent link="base_link"/><child link="arm_link"/>
    <origin xyz="0.3 0 -0.1"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="50" velocity="1"/>
  </joint>
  <link name="arm_link">
    <inertial><origin xyz="0.1 0 0"/><mass value="0.8"/>
      <inertia ixx="0.00016" ixy="0" ixz="0" iyy="0.00275" iyz="0" izz="0.00275"/></inertial>
    <visual><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.2"/></geometry><material name="yellow"/></visual>
    <collision><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.02" length="0.2"/></geometry></collision>
  </link>
  <gazebo>
    <plugin filename="gz-sim-hydrodynamics-system" name="gz::sim::systems::Hydrodynamics">
      <link_name>base_link</link_name>
      <xDotU>-10</xDotU><yDotV>-20</yDotV><zDotW>-30</zDotW><kDotP>-1</kDotP><mDotQ>-2</mDotQ><nDotR>-3</nDotR>
      <xU>-5</xU><yV>-6</yV><zW>-7</zW><kP>-1</kP><mQ>-1.5</mQ><nR>-1.2</nR>
      <xUabsU>-20</xUabsU><yVabsV>-30</yVabsV><zWabsW>-40</zWabsW><kPabsP>-2</kPabsP><mQabsQ>-3</mQabsQ><nRabsR>-2.5</nRabsR>
      <xRabsQ>-0.5</xRabsQ>
      <default_current>0.2 -0.1 0</default_current>
    </plugin>
    <plugin filename="gz-sim-hydrodynamics-system" name="gz::sim::systems::Hydrodynamics">
      <link_name>arm_link</link_name>
      <yDotV>-0.3</yDotV><zDotW>-0.3</zDotW>
      <yVabsV>-0.9</yVabsV><zWabsW>-0.9</zWabsW>
      <default_current>0.2 -0.1 0</default_current>
    </plugin>
    <plugin filename="gz-sim-buoyancy-system" name="gz::sim::systems::Buoyancy">
      <uniform_fluid_density>1025</uniform_fluid_density>
    </plugin>
  </gazebo>
</robot>
