<?xml version="1.0"?>
<!-- A BlueROV2-like vehicle with 6 gz-sim Thruster systems and a 2-joint arm whose wrist carries a thruster (written for vmpin tests) -->
<robot name="rov6_gz_arm">
  <link name="base_link">
    <inertial><origin xyz="0 0 -0.02"/><mass value="13.5"/>
      <inertia ixx="0.26" ixy="0" ixz="0" iyy="0.23" iyz="0" izz="0.37"/></inertial>
    <collision><geometry><box size="0.45 0.34 0.25"/></geometry></collision>
  </link>
  <link name="thruster_0">
    <inertial><origin xyz="0 0 0"/><mass value="0.002"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_0_joint" type="continuous">
    <origin xyz="0.156 0.111 0.0" rpy="0.3 0.0 0.2"/>
    <parent link="base_link"/><child link="thruster_0"/><axis xyz="0.707106781187 -0.707106781187 0"/>
  </joint>
  <link name="thruster_1">
    <inertial><origin xyz="0 0 0"/><mass value="0.002"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_1_joint" type="continuous">
    <origin xyz="0.156 -0.111 0.0" rpy="0.3 0.0 0.2"/>
    <parent link="base_link"/><child link="thruster_1"/><axis xyz="0.707106781187 0.707106781187 0"/>
  </joint>
  <link name="thruster_2">
    <inertial><origin xyz="0 0 0"/><mass value="0.002"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_2_joint" type="continuous">
    <origin xyz="-0.156 0.111 0.0" rpy="0.3 0.0 0.2"/>
    <parent link="base_link"/><child link="thruster_2"/><axis xyz="-0.707106781187 -0.707106781187 0"/>
  </joint>
  <link name="thruster_3">
    <inertial><origin xyz="0 0 0"/><mass value="0.002"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_3_joint" type="continuous">
    <origin xyz="-0.156 -0.111 0.0" rpy="0.3 0.0 0.2"/>
    <parent link="base_link"/><child link="thruster_3"/><axis xyz="-0.707106781187 0.707106781187 0"/>
  </joint>
  <link name="thruster_4">
    <inertial><origin xyz="0 0 0"/><mass value="0.002"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_4_joint" type="continuous">
    <origin xyz="0.0 0.218 0.085" rpy="0.3 0.0 0.2"/>
    <parent link="base_link"/><child link="thruster_4"/><axis xyz="0 0 1"/>
  </joint>
  <link name="thruster_5">
    <inertial><origin xyz="0 0 0"/><mass value="0.002"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_5_joint" type="continuous">
    <origin xyz="0.0 -0.218 0.085" rpy="0.3 0.0 0.2"/>
    <parent link="base_link"/><child link="thruster_5"/><axis xyz="0 0 1"/>
  </joint>
  <link name="arm_1">
    <inertial><origin xyz="0 0 0"/><mass value="1.2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="arm_2">
    <inertial><origin xyz="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.006"/></inertial>
  </link>
  <link name="wrist_thruster">
    <inertial><origin xyz="0 0 0"/><mass value="0.002"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="shoulder" type="revolute"><origin xyz="0.2 0 -0.15" rpy="0 0 0"/>
    <parent link="base_link"/><child link="arm_1"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><origin xyz="0.3 0 0" rpy="0 0 0"/>
    <parent link="arm_1"/><child link="arm_2"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
  <joint name="wrist_thruster_joint" type="continuous"><origin xyz="0.25 0.02 0" rpy="0 0.4 0"/>
    <parent link="arm_2"/><child link="wrist_thruster"/><axis xyz="0 0.6 0.8"/></joint>
  <gazebo>
    <plugin filename="gz-sim-thruster-system" name="gz::sim::systems::Thruster">
      <joint_name>thruster_0_joint</joint_name>
      <thrust_coefficient>0.004422</thrust_coefficient>
      <fluid_density>1000</fluid_density>
      <propeller_diameter>0.2</propeller_diameter>
      <max_thrust_cmd>50</max_thrust_cmd>
      <min_thrust_cmd>-40</min_thrust_cmd>
    </plugin>
  </gazebo>
  <gazebo>
    <plugin filename="gz-sim-thruster-system" name="gz::sim::systems::Thruster">
      <joint_name>thruster_1_joint</joint_name>
      <thrust_coefficient>0.004422</thrust_coefficient>
      <fluid_density>1000</fluid_density>
      <propeller_diameter>0.2</propeller_diameter>
      <max_thrust_cmd>50</max_thrust_cmd>
      <min_thrust_cmd>-40</min_thrust_cmd>
    </plugin>
  </gazebo>
  <gazebo>
    <plugin filename="gz-sim-thruster-system" name="gz::sim::systems::Thruster">
      <joint_name>thruster_2_joint</joint_name>
      <thrust_coefficient>0.004422</thrust_coefficient>
      <fluid_density>1000</fluid_density>
      <propeller_diameter>0.2</propeller_diameter>
      <max_thrust_cmd>50</max_thrust_cmd>
      <min_thrust_cmd>-40</min_thrust_cmd>
    </plugin>
  </gazebo>
  <gazebo>
    <plugin filename="gz-sim-thruster-system" name="gz::sim::systems::Thruster">
      <joint_name>thruster_3_joint</joint_name>
      <thrust_coefficient>0.004422</thrust_coefficient>
      <fluid_density>1000</fluid_density>
      <propeller_diameter>0.2</propeller_diameter>
      <max_thrust_cmd>50</max_thrust_cmd>
      <min_thrust_cmd>-40</min_thrust_cmd>
    </plugin>
  </gazebo>
  <gazebo>
    <plugin filename="gz-sim-thruster-system" name="gz::sim::systems::Thruster">
      <joint_name>thruster_4_joint</joint_name>
      <thrust_coefficient>0.004422</thrust_coefficient>
      <fluid_density>1000</fluid_density>
      <propeller_diameter>0.2</propeller_diameter>
      <max_thrust_cmd>50</max_thrust_cmd>
      <min_thrust_cmd>-40</min_thrust_cmd>
    </plugin>
  </gazebo>
  <gazebo>
    <plugin filename="gz-sim-thruster-system" name="gz::sim::systems::Thruster">
      <joint_name>thruster_5_joint</joint_name>
      <thrust_coefficient>0.004422</thrust_coefficient>
      <fluid_density>1000</fluid_density>
      <propeller_diameter>0.2</propeller_diameter>
      <max_thrust_cmd>50</max_thrust_cmd>
      <min_thrust_cmd>-40</min_thrust_cmd>
    </plugin>
  </gazebo>
  <gazebo>
    <plugin filename="gz-sim-thruster-system" name="gz::sim::systems::Thruster">
      <joint_name>wrist_thruster_joint</joint_name>
      <use_angvel_cmd>true</use_angvel_cmd>
      <thrust_coefficient>0.004</thrust_coefficient>
      <fluid_density>1000</fluid_density>
      <propeller_diameter>0.1</propeller_diameter>
      <max_thrust_cmd>100</max_thrust_cmd>
      <min_thrust_cmd>-100</min_thrust_cmd>
    </plugin>
  </gazebo>
</robot>
