<?xml version="1.0"?>
<!-- A vehicle with added mass carrying a light 3-joint arm whose links have added mass too (not
     symmetric about their axes: no coordinate leaves the box), one joint about an unaligned axis
     and a tool joint with 0.02 rad of range. For tests/test_certify.py: the second-order enclosure
     and the certificate against Pinocchio's M plus the fluid's added mass. -->
<robot name="wet_arm3">
  <link name="hull">
    <inertial><mass value="15"/><inertia ixx="0.3" ixy="0" ixz="0" iyy="0.25" iyz="0" izz="0.4"/></inertial>
  </link>
  <link name="l1">
    <inertial><origin xyz="0.04 0.01 0"/><mass value="0.4"/>
      <inertia ixx="2e-4" ixy="0" ixz="0" iyy="3e-4" iyz="0" izz="4e-4"/></inertial>
  </link>
  <link name="l2">
    <inertial><origin xyz="0.12 0 0.01"/><mass value="0.5"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="9e-4" iyz="0" izz="8e-4"/></inertial>
  </link>
  <link name="tool">
    <inertial><origin xyz="0.05 0.005 0"/><mass value="0.2"/>
      <inertia ixx="5e-5" ixy="0" ixz="0" iyy="2e-4" iyz="0" izz="1.5e-4"/></inertial>
  </link>
  <joint name="yaw" type="revolute"><parent link="hull"/><child link="l1"/>
    <origin xyz="0.2 0 -0.1"/><axis xyz="0 0 1"/><limit lower="-1.2" upper="1.2" effort="10" velocity="1"/></joint>
  <joint name="pitch" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.08 0 0"/><axis xyz="0 0.6 0.8"/><limit lower="-1.0" upper="1.4" effort="10" velocity="1"/></joint>
  <joint name="tool_pitch" type="revolute"><parent link="l2"/><child link="tool"/>
    <origin xyz="0.24 0 0"/><axis xyz="0 1 0"/><limit lower="0.30" upper="0.32" effort="5" velocity="1"/></joint>
  <gazebo>
    <plugin name="uuv_plugin" filename="libuuv_underwater_object_ros_plugin.so">
      <fluid_density>1000.0</fluid_density>
      <link name="hull">
        <volume>0.015</volume>
        <center_of_buoyancy>0 0 0.01</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>5.0 0 0 0 0 0  0 8.0 0 0 0 0  0 0 14.0 0 0 0  0 0 0 0.15 0 0  0 0 0 0 0.12 0  0 0 0 0 0 0.2</added_mass>
        </hydrodynamic_model>
      </link>
      <link name="l2">
        <volume>0.0002</volume>
        <center_of_buoyancy>0.12 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0.02 0 0 0 0 0  0 0.2 0 0 0 0.012  0 0 0.25 0 -0.015 0  0 0 0 1e-5 0 0  0 0 -0.015 0 0.0012 0  0 0.012 0 0 0 0.001</added_mass>
        </hydrodynamic_model>
      </link>
      <link name="tool">
        <volume>0.00005</volume>
        <center_of_buoyancy>0.05 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0.005 0 0 0 0 0  0 0.04 0 0 0 0.002  0 0 0.06 0 -0.003 0  0 0 0 2e-6 0 0  0 0 -0.003 0 0.0002 0  0 0.002 0 0 0 0.00015</added_mass>
        </hydrodynamic_model>
      </link>
    </plugin>
  </gazebo>
</robot>
