<?xml version="1.0"?>
<!-- vmpin test model (hand-written for vmpin): RexROV's uuv_simulator block as rexrov.gazebo.xacro gives it (its added mass is not symmetric: A[2][5] = 10.774, A[5][2] = 10.775), on RexROV's rigid body with a small arm link -->
<robot name="rexrov_verbatim">
  <material name="yellow"><color rgba="0.95 0.75 0.1 1"/></material>
  <link name="base_link">
    <inertial><origin xyz="0 0 0"/><mass value="1862.87"/>
      <inertia ixx="525.39" ixy="0" ixz="0" iyy="794.20" iyz="0" izz="691.23"/></inertial>
    <visual><geometry><box size="2.6 1.5 1.6"/></geometry><material name="yellow"/></visual>
    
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
        <volume>1.83826</volume>
        <center_of_buoyancy>0.0 0.0 0.3</center_of_buoyancy>
        <neutrally_buoyant>0</neutrally_buoyant>
        <box><width>1.5</width><length>2.6</length><height>1.6</height></box>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>779.79 -6.8773 -103.32  8.5426 -165.54 -7.8033
                    -6.8773    1222   51.29  409.44 -5.8488  62.726
                    -103.32   51.29  3659.9  6.1112 -386.42  10.774
                     8.5426  409.44  6.1112   534.9 -10.027  21.019
                    -165.54 -5.8488 -386.42 -10.027  842.69 -1.1162
                    -7.8033  62.726  10.775  21.019 -1.1162  224.32</added_mass>
          <linear_damping>-74.82 -69.48 -728.4 -268.8 -309.77 -105</linear_damping>
          <quadratic_damping>-748.22 -992.53 -1821.01 -672 -774.44 -523.27</quadratic_damping>
        </hydrodynamic_model>
      </link>
    </plugin>
  </gazebo>
</robot>
