<?xml version="1.0"?>
<!-- vmpin test model (hand-written for vmpin): a 30 kg inspection ROV with a 2-joint arm and
     uuv_simulator hydrodynamics (fossen type, Fossen-frame values, damping negative). Units: millimetres (kg, mm, s).
     tests/data/hydro/README.md says how the millimetre twin follows from the SI file. -->
<robot name="rov_arm2">
  <material name="yellow"><color rgba="0.95 0.75 0.1 1"/></material>
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="hull">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="30"/>
      <inertia ixx="1025000" ixy="0" ixz="0" iyy="2000000" iyz="0" izz="2225000"/>
    </inertial>
    <visual><geometry><box size="800 500 400"/></geometry><material name="yellow"/></visual>
  </link>
  <joint name="arm_pitch" type="revolute">
    <parent link="hull"/><child link="arm_link1"/>
    <origin xyz="400 0 -150"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="50" velocity="1"/>
  </joint>
  <link name="arm_link1">
    <inertial>
      <origin xyz="150 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="540" ixy="0" ixz="0" iyy="9270" iyz="0" izz="9270"/>
    </inertial>
    <visual><origin xyz="150 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="30" length="300"/></geometry><material name="grey"/></visual>
  </link>
  <joint name="arm_roll" type="revolute">
    <parent link="arm_link1"/><child link="arm_link2"/>
    <origin xyz="300 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="20" velocity="2"/>
  </joint>
  <link name="arm_link2">
    <inertial>
      <origin xyz="60 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="156.25" ixy="0" ixz="0" iyy="678.13" iyz="0" izz="678.13"/>
    </inertial>
    <visual><origin xyz="60 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="25" length="120"/></geometry><material name="grey"/></visual>
  </link>
  <gazebo>
    <plugin name="uuv_plugin" filename="libuuv_underwater_object_ros_plugin.so">
      <fluid_density>1.028e-06</fluid_density>
      <flow_velocity_topic>hydrodynamics/current_velocity</flow_velocity_topic>
      <link name="hull">
        <neutrally_buoyant>0</neutrally_buoyant>
        <volume>29500000</volume>
        <box><width>500</width><length>800</length><height>400</height></box>
        <center_of_buoyancy>0 0 50</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>12 0 0 0 -800 0 0 20 0 500 0 -300 0 0 25 0 0 0 0 500 0 600000 0 0 -800 0 0 0 1000000 0 0 -300 0 0 0 800000</added_mass>
          <linear_damping>-8 -12 -15 -1200000 -1500000 -1000000</linear_damping>
          <linear_damping_forward_speed>-0.002 -0.003 -0.003 -200 -300 -200</linear_damping_forward_speed>
          <quadratic_damping>-0.03 -0.045 -0.05 -2000000 -2500000 -1800000</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="arm_link1">
        <volume>848230.016</volume>
        <center_of_buoyancy>150 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 0.871980457 0 0 0 130.797069 0 0 0.871980457 0 -130.797069 0 0 0 0 0 0 0 0 0 -130.797069 0 26159.4137 0 0 130.797069 0 0 0 26159.4137</added_mass>
          <quadratic_damping>-0.00130797069 -0.0101772 -0.0101772 0 -68696.1 -68696.1</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="arm_link2">
        <neutrally_buoyant>1</neutrally_buoyant>
        <center_of_buoyancy>60 0 5</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 0.25 0 0 0 0 0 0 0.25 0 0 0 0 0 0 0 0 0 0 0 0 0 1200 0 0 0 0 0 0 1200</added_mass>
          <linear_damping>-0.1 -0.5 -0.5 -2000 -10000 -10000</linear_damping>
        </hydrodynamic_model>
      </link>
    </plugin>
  </gazebo>
</robot>
