<?xml version="1.0"?>
<!-- sdf_rov/model.sdf written the URDF way by hand for vmpin's SDF tests: each link's frame at its
     joint, the universal joint as two revolute joints with a massless link between. -->
<robot name="sdf_rov_twin">
  <link name="hull">
    <inertial><origin xyz="0.1 0 0"/><mass value="30"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="2.2"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.6 0.4 0.12"/></geometry></collision>
  </link>
  <link name="upper">
    <inertial><origin xyz="0.2 0 0"/><mass value="2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="hull"/><child link="upper"/>
    <origin xyz="0.3 0.1 -0.1" rpy="0 0 1.5707963267948966"/><axis xyz="0 -1 0"/>
    <limit lower="-1.5" upper="1.5" effort="1e6" velocity="1e6"/><dynamics damping="0.5"/>
  </joint>
  <link name="fore">
    <inertial><origin xyz="0.15 0 0"/><mass value="1"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="elbow" type="prismatic">
    <parent link="upper"/><child link="fore"/><origin xyz="0.35 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="0.2" effort="1e6" velocity="1e6"/>
  </joint>
  <link name="wrist_cross"/>
  <link name="hand">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="wrist" type="continuous">
    <parent link="fore"/><child link="wrist_cross"/><origin xyz="0.35 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="wrist_2" type="continuous">
    <parent link="wrist_cross"/><child link="hand"/><axis xyz="0 1 0"/>
  </joint>
  <link name="finger">
    <inertial><origin xyz="0 0 0"/><mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="grip" type="prismatic">
    <parent link="hand"/><child link="finger"/><origin xyz="0.1 0 0.02"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.04" effort="1e6" velocity="1e6"/>
  </joint>
  <gazebo>
    <plugin filename="gz-sim-hydrodynamics-system" name="gz::sim::systems::Hydrodynamics">
      <link_name>hull</link_name>
      <xDotU>-10</xDotU><yDotV>-20</yDotV><zDotW>-30</zDotW><kDotP>-1</kDotP><mDotQ>-2</mDotQ><nDotR>-3</nDotR>
      <xU>-5</xU><yV>-6</yV><zW>-7</zW><kP>-1</kP><mQ>-1.5</mQ><nR>-1.2</nR>
      <xUabsU>-20</xUabsU><yVabsV>-30</yVabsV><zWabsW>-40</zWabsW><kPabsP>-2</kPabsP><mQabsQ>-3</mQabsQ><nRabsR>-2.5</nRabsR>
    </plugin>
    <plugin filename="gz-sim-hydrodynamics-system" name="gz::sim::systems::Hydrodynamics">
      <link_name>upper</link_name>
      <yDotV>-0.3</yDotV><zDotW>-0.3</zDotW><yVabsV>-0.9</yVabsV><zWabsW>-0.9</zWabsW>
    </plugin>
    <plugin filename="gz-sim-buoyancy-system" name="gz::sim::systems::Buoyancy">
      <uniform_fluid_density>1025</uniform_fluid_density>
    </plugin>
  </gazebo>
</robot>
