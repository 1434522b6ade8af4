<?xml version="1.0"?>
<!-- vmpin test model (hand-written for vmpin): a damping value that is not a number -->
<robot name="bad_not_a_number">
  <material name="yellow"><color rgba="0.95 0.75 0.1 1"/></material>
  <link name="base_link">
    <inertial><origin xyz="0 0 0"/><mass value="30"/>
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="2.0" iyz="0" izz="2.2"/></inertial>
    <visual><geometry><box size="0.8 0.5 0.4"/></geometry><material name="yellow"/></visual>
    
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
    
  </link>
  <gazebo>
    <plugin name="uuv_plugin" filename="libuuv_underwater_object_ros_plugin.so">
      <fluid_density>1028</fluid_density>
      <link name="base_link">
        <volume>0.03</volume>
        <center_of_buoyancy>0 0 0.05</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>10 0 0 0 0 0 0 20 0 0 0 0 0 0 30 0 0 0 0 0 0 1 0 0 0 0 0 0 2 0 0 0 0 0 0 3</added_mass>
          <linear_damping>-5 -5 -5 -1 -1 abc</linear_damping>
          <quadratic_damping>-10 -10 -10 -1 -1 -1</quadratic_damping>
        </hydrodynamic_model>
      </link>
    </plugin>
  </gazebo>
</robot>
