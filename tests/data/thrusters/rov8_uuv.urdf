<?xml version="1.0"?>
<!-- A BlueROV2-Heavy-like vehicle, 8 thrusters in uuv_simulator blocks (written for vmpin tests) -->
<robot name="rov8_uuv">
  <link name="base_link">
    <inertial><origin xyz="0 0 -0.02"/><mass value="13.5"/>
      <inertia ixx="0.26" ixy="0" ixz="0" iyy="0.23" iyz="0" izz="0.37"/></inertial>
    <collision><geometry><box size="0.45 0.34 0.25"/></geometry></collision>
  </link>
  <link name="thruster_0">
    <inertial><origin xyz="0 0 0"/><mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_0_joint" type="continuous">
    <origin xyz="0.156 0.111 0.0" rpy="0 0 -0.7853981633974483"/>
    <parent link="base_link"/><child link="thruster_0"/><axis xyz="1 0 0"/>
  </joint>
  <link name="thruster_1">
    <inertial><origin xyz="0 0 0"/><mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_1_joint" type="continuous">
    <origin xyz="0.156 -0.111 0.0" rpy="0 0 0.7853981633974483"/>
    <parent link="base_link"/><child link="thruster_1"/><axis xyz="1 0 0"/>
  </joint>
  <link name="thruster_2">
    <inertial><origin xyz="0 0 0"/><mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_2_joint" type="continuous">
    <origin xyz="-0.156 0.111 0.0" rpy="0 0 -2.356194490192345"/>
    <parent link="base_link"/><child link="thruster_2"/><axis xyz="1 0 0"/>
  </joint>
  <link name="thruster_3">
    <inertial><origin xyz="0 0 0"/><mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_3_joint" type="continuous">
    <origin xyz="-0.156 -0.111 0.0" rpy="0 0 2.356194490192345"/>
    <parent link="base_link"/><child link="thruster_3"/><axis xyz="1 0 0"/>
  </joint>
  <link name="thruster_4">
    <inertial><origin xyz="0 0 0"/><mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_4_joint" type="continuous">
    <origin xyz="0.12 0.218 0.085" rpy="0 -1.5707963267948966 0"/>
    <parent link="base_link"/><child link="thruster_4"/><axis xyz="1 0 0"/>
  </joint>
  <link name="thruster_5">
    <inertial><origin xyz="0 0 0"/><mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_5_joint" type="continuous">
    <origin xyz="0.12 -0.218 0.085" rpy="0 1.5707963267948966 0"/>
    <parent link="base_link"/><child link="thruster_5"/><axis xyz="1 0 0"/>
  </joint>
  <link name="thruster_6">
    <inertial><origin xyz="0 0 0"/><mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_6_joint" type="continuous">
    <origin xyz="-0.12 0.218 0.085" rpy="0 1.5707963267948966 0"/>
    <parent link="base_link"/><child link="thruster_6"/><axis xyz="1 0 0"/>
  </joint>
  <link name="thruster_7">
    <inertial><origin xyz="0 0 0"/><mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/></inertial>
  </link>
  <joint name="thruster_7_joint" type="continuous">
    <origin xyz="-0.12 -0.218 0.085" rpy="0 -1.5707963267948966 0"/>
    <parent link="base_link"/><child link="thruster_7"/><axis xyz="1 0 0"/>
  </joint>
  <gazebo>
    <plugin name="thruster_0_plugin" filename="libuuv_thruster_ros_plugin.so">
      <linkName>thruster_0</linkName>
      <jointName>thruster_0_joint</jointName>
      <thrusterID>0</thrusterID>
      <gain>1</gain>
      <clampMax>100</clampMax>
      <clampMin>-100</clampMin>
      <thrust_efficiency>1</thrust_efficiency>
      <propeller_efficiency>1</propeller_efficiency>
      <dynamics><type>FirstOrder</type><timeConstant>0.05</timeConstant></dynamics>
      <conversion><type>Basic</type><rotorConstant>0.004</rotorConstant></conversion>
    </plugin>
  </gazebo>
  <gazebo>
    <plugin name="thruster_1_plugin" filename="libuuv_thruster_ros_plugin.so">
      <linkName>thruster_1</linkName>
      <jointName>thruster_1_joint</jointName>
      <thrusterID>1</thrusterID>
      <gain>1</gain>
      <clampMax>100</clampMax>
      <clampMin>-100</clampMin>
      <thrust_efficiency>1</thrust_efficiency>
      <propeller_efficiency>1</propeller_efficiency>
      <dynamics><type>FirstOrder</type><timeConstant>0.05</timeConstant></dynamics>
      <conversion><type>Basic</type><rotorConstant>0.004</rotorConstant></conversion>
    </plugin>
  </gazebo>
  <gazebo>
    <plugin name="thruster_2_plugin" filename="libuuv_thruster_ros_plugin.so">
      <linkName>thruster_2</linkName>
      <jointName>thruster_2_joint</jointName>
      <thrusterID>2</thrusterID>
      <gain>1</gain>
      <clampMax>100</clampMax>
      <clampMin>-100</clampMin>
      <thrust_efficiency>1</thrust_efficiency>
      <propeller_efficiency>1</propeller_efficiency>
      <dynamics><type>FirstOrder</type><timeConstant>0.05</timeConstant></dynamics>
      <conversion><type>Basic</type><rotorConstant>0.004</rotorConstant></conversion>
    </plugin>
  </gazebo>
  <gazebo>
    <plugin name="thruster_3_plugin" filename="libuuv_thruster_ros_plugin.so">
      <linkName>thruster_3</linkName>
      <jointName>thruster_3_joint</jointName>
      <thrusterID>3</thrusterID>
      <gain>1</gain>
      <clampMax>100</clampMax>
      <clampMin>-100</clampMin>
      <thrust_efficiency>1</thrust_efficiency>
      <propeller_efficiency>1</propeller_efficiency>
      <dynamics><type>FirstOrder</type><timeConstant>0.05</timeConstant></dynamics>
      <conversion><type>Basic</type><rotorConstant>0.004</rotorConstant></conversion>
    </plugin>
  </gazebo>
  <gazebo>
    <plugin name="thruster_4_plugin" filename="libuuv_thruster_ros_plugin.so">
      <linkName>thruster_4</linkName>
      <jointName>thruster_4_joint</jointName>
      <thrusterID>4</thrusterID>
      <gain>1</gain>
      <clampMax>100</clampMax>
      <clampMin>-100</clampMin>
      <thrust_efficiency>1</thrust_efficiency>
      <propeller_efficiency>1</propeller_efficiency>
      <dynamics><type>FirstOrder</type><timeConstant>0.05</timeConstant></dynamics>
      <conversion><type>Basic</type><rotorConstant>0.004</rotorConstant></conversion>
    </plugin>
  </gazebo>
  <gazebo>
    <plugin name="thruster_5_plugin" filename="libuuv_thruster_ros_plugin.so">
      <linkName>thruster_5</linkName>
      <jointName>thruster_5_joint</jointName>
      <thrusterID>5</thrusterID>
      <gain>1</gain>
      <clampMax>100</clampMax>
      <clampMin>-100</clampMin>
      <thrust_efficiency>1</thrust_efficiency>
      <propeller_efficiency>1</propeller_efficiency>
      <dynamics><type>FirstOrder</type><timeConstant>0.05</timeConstant></dynamics>
      <conversion><type>Basic</type><rotorConstant>0.004</rotorConstant></conversion>
    </plugin>
  </gazebo>
  <gazebo>
    <plugin name="thruster_6_plugin" filename="libuuv_thruster_ros_plugin.so">
      <linkName>thruster_6</linkName>
      <jointName>thruster_6_joint</jointName>
      <thrusterID>6</thrusterID>
      <gain>1</gain>
      <clampMax>100</clampMax>
      <clampMin>-100</clampMin>
      <thrust_efficiency>1</thrust_efficiency>
      <propeller_efficiency>1</propeller_efficiency>
      <dynamics><type>FirstOrder</type><timeConstant>0.05</timeConstant></dynamics>
      <conversion><type>Basic</type><rotorConstant>0.004</rotorConstant></conversion>
    </plugin>
  </gazebo>
  <gazebo>
    <plugin name="thruster_7_plugin" filename="libuuv_thruster_ros_plugin.so">
      <linkName>thruster_7</linkName>
      <jointName>thruster_7_joint</jointName>
      <thrusterID>7</thrusterID>
      <gain>1</gain>
      <clampMax>100</clampMax>
      <clampMin>-100</clampMin>
      <thrust_efficiency>1</thrust_efficiency>
      <propeller_efficiency>1</propeller_efficiency>
      <dynamics><type>FirstOrder</type><timeConstant>0.05</timeConstant></dynamics>
      <conversion><type>Basic</type><rotorConstant>0.004</rotorConstant></conversion>
    </plugin>
  </gazebo>
</robot>
