<?xml version="1.0"?>
<!-- vmpin test model (hand-written for vmpin): a 30 kg inspection ROV with a 2-joint arm and
     uuv_simulator hydrodynamics (fossen type, Fossen-frame values, damping negative). Units: metres (SI).
     tests/data/hydro/README.md says how the millimetre twin follows from the SI file. -->
<robot name="rov_arm2">
  <material name="yellow"><color rgba="0.95 0.75 0.1 1"/></material>
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="hull">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="30"/>
      <inertia ixx="1.025" ixy="0" ixz="0" iyy="2" iyz="0" izz="2.225"/>
    </inertial>
    <visual><geometry><box size="0.8 0.5 0.4"/></geometry><material name="yellow"/></visual>
  </link>
  <joint name="arm_pitch" type="revolute">
    <parent link="hull"/><child link="arm_link1"/>
    <origin xyz="0.4 0 -0.15"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="50" velocity="1"/>
  </joint>
  <link name="arm_link1">
    <inertial>
      <origin xyz="0.15 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00054" ixy="0" ixz="0" iyy="0.00927" iyz="0" izz="0.00927"/>
    </inertial>
    <visual><origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.3"/></geometry><material name="grey"/></visual>
  </link>
  <joint name="arm_roll" type="revolute">
    <parent link="arm_link1"/><child link="arm_link2"/>
    <origin xyz="0.3 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="20" velocity="2"/>
  </joint>
  <link name="arm_link2">
    <inertial>
      <origin xyz="0.06 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00015625" ixy="0" ixz="0" iyy="0.00067813" iyz="0" izz="0.00067813"/>
    </inertial>
    <visual><origin xyz="0.06 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.12"/></geometry><material name="grey"/></visual>
  </link>
  <gazebo>
    <plugin name="uuv_plugin" filename="libuuv_underwater_object_ros_plugin.so">
      <fluid_density>1028</fluid_density>
      <flow_velocity_topic>hydrodynamics/current_velocity</flow_velocity_topic>
      <link name="hull">
        <neutrally_buoyant>0</neutrally_buoyant>
        <volume>0.0295</volume>
        <box><width>0.5</width><length>0.8</length><height>0.4</height></box>
        <center_of_buoyancy>0 0 0.05</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>12 0 0 0 -0.8 0 0 20 0 0.5 0 -0.3 0 0 25 0 0 0 0 0.5 0 0.6 0 0 -0.8 0 0 0 1 0 0 -0.3 0 0 0 0.8</added_mass>
          <linear_damping>-8 -12 -15 -1.2 -1.5 -1</linear_damping>
          <linear_damping_forward_speed>-2 -3 -3 -0.2 -0.3 -0.2</linear_damping_forward_speed>
          <quadratic_damping>-30 -45 -50 -2 -2.5 -1.8</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="arm_link1">
        <volume>0.000848230016</volume>
        <center_of_buoyancy>0.15 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 0.871980457 0 0 0 0.130797069 0 0 0.871980457 0 -0.130797069 0 0 0 0 0 0 0 0 0 -0.130797069 0 0.0261594137 0 0 0.130797069 0 0 0 0.0261594137</added_mass>
          <quadratic_damping>-1.30797069 -10.1772 -10.1772 0 -0.0686961 -0.0686961</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="arm_link2">
        <neutrally_buoyant>1</neutrally_buoyant>
        <center_of_buoyancy>0.06 0 0.005</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 0.25 0 0 0 0 0 0 0.25 0 0 0 0 0 0 0 0 0 0 0 0 0 0.0012 0 0 0 0 0 0 0.0012</added_mass>
          <linear_damping>-0.1 -0.5 -0.5 -0.002 -0.01 -0.01</linear_damping>
        </hydrodynamic_model>
      </link>
    </plugin>
  </gazebo>
</robot>
