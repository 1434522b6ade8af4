<?xml version="1.0"?>
<!--
  bluerov2_heavy_arm4: a BlueROV2 Heavy with a light 4-joint electric arm (vmpin bundled model).
  Frames: x forward, y port (left), z up. Units: SI (m, kg, kg m^2, rad).
  Vehicle: the BlueROV2 Heavy parameters of von Benzon et al. (2022, J. Mar. Sci. Eng. 10, 1898),
  through copies that cite them (src/vmpin/urdf/README.md): mass, inertia, volume, centre of
  buoyancy, added mass, linear and quadratic damping, fresh water (rho = 1000).
  Arm: a scaled estimate in the class of 4-function light electric arms (not any product's data):
  aluminium cylinders r 0.02 m along the link x axis, I_axial = m r^2 / 2,
  I_transverse = m (3 r^2 + L^2) / 12, with strip-theory added mass, drag and buoyancy (README).
  Hydrodynamics: the uuv_simulator plugin block at the end (Fossen-frame values, damping negative).
-->
<robot name="bluerov2_heavy_arm4">
  <material name="rov_blue"><color rgba="0.15 0.35 0.85 1.0"/></material>
  <material name="arm_grey"><color rgba="0.55 0.57 0.60 1.0"/></material>
  <material name="joint_black"><color rgba="0.12 0.12 0.12 1.0"/></material>

  <!-- vehicle: BlueROV2 Heavy, 13.5 kg, drawn as a 0.457 x 0.575 x 0.254 m box -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="13.5"/>
      <inertia ixx="0.26" ixy="0" ixz="0" iyy="0.23" iyz="0" izz="0.37"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.457 0.575 0.254"/></geometry>
      <material name="rov_blue"/>
    </visual>
  </link>

  <!-- arm mounting plate under the front: solid box 0.06 x 0.06 x 0.02 m, 0.1 kg -->
  <joint name="arm_mount_joint" type="fixed">
    <parent link="base_link"/>
    <child link="arm_mount"/>
    <origin xyz="0.23 0 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="arm_mount">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.33333e-05" ixy="0" ixz="0" iyy="3.33333e-05" iyz="0" izz="6e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.02"/></geometry>
      <material name="joint_black"/>
    </visual>
  </link>

  <!-- 1: yaw, cylinder L 0.06, 0.25 kg -->
  <joint name="arm_yaw" type="revolute">
    <parent link="arm_mount"/>
    <child link="arm_yaw_link"/>
    <origin xyz="0.03 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="10" velocity="1.5"/>
  </joint>
  <link name="arm_yaw_link">
    <inertial>
      <origin xyz="0.03 0 0" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="5e-05" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.06"/></geometry>
      <material name="joint_black"/>
    </visual>
  </link>

  <!-- 2: shoulder pitch, upper arm L 0.15, 0.30 kg -->
  <joint name="arm_shoulder" type="revolute">
    <parent link="arm_yaw_link"/>
    <child link="arm_upper"/>
    <origin xyz="0.06 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1.5"/>
  </joint>
  <link name="arm_upper">
    <inertial>
      <origin xyz="0.075 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="6e-05" ixy="0" ixz="0" iyy="0.0005925" iyz="0" izz="0.0005925"/>
    </inertial>
    <visual>
      <origin xyz="0.075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.15"/></geometry>
      <material name="arm_grey"/>
    </visual>
  </link>

  <!-- 3: elbow pitch, forearm L 0.13, 0.25 kg -->
  <joint name="arm_elbow" type="revolute">
    <parent link="arm_upper"/>
    <child link="arm_forearm"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1.5"/>
  </joint>
  <link name="arm_forearm">
    <inertial>
      <origin xyz="0.065 0 0" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="5e-05" ixy="0" ixz="0" iyy="0.000377083" iyz="0" izz="0.000377083"/>
    </inertial>
    <visual>
      <origin xyz="0.065 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.13"/></geometry>
      <material name="arm_grey"/>
    </visual>
  </link>

  <!-- 4: wrist roll with the gripper, L 0.10, 0.25 kg -->
  <joint name="arm_wrist_roll" type="revolute">
    <parent link="arm_forearm"/>
    <child link="arm_wrist"/>
    <origin xyz="0.13 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="10" velocity="1.5"/>
  </joint>
  <link name="arm_wrist">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="5e-05" ixy="0" ixz="0" iyy="0.000233333" iyz="0" izz="0.000233333"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.1"/></geometry>
      <material name="joint_black"/>
    </visual>
  </link>

  <!-- Hydrodynamics and hydrostatics, uuv_simulator's UnderwaterObjectPlugin format (Fossen frame,
       damping negative). base_link: von Benzon et al. 2022 (README); its centre of buoyancy
       r_b = (0, 0, -0.01) m in their NED body frame is (0, 0, 0.01) in this link's frame.
       Arm links: strip-theory cylinders at the link origin, rho = 1000 (README). -->
  <gazebo>
    <plugin name="uuv_plugin" filename="libuuv_underwater_object_ros_plugin.so">
      <fluid_density>1000.0</fluid_density>
      <link name="base_link">
        <volume>0.0134</volume>
        <center_of_buoyancy>0 0 0.01</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>
            6.36 0 0 0 0 0
            0 7.12 0 0 0 0
            0 0 18.69 0 0 0
            0 0 0 0.189 0 0
            0 0 0 0 0.135 0
            0 0 0 0 0 0.222
          </added_mass>
          <linear_damping>-13.7 0 -33.0 0 -0.8 0</linear_damping>
          <quadratic_damping>-141.0 -217.0 -190.0 -1.19 -0.47 -1.5</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="arm_yaw_link">
        <volume>7.53982e-05</volume>
        <center_of_buoyancy>0.03 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 0.0753982 0 0 0 0.00226195 0 0 0.0753982 0 -0.00226195 0 0 0 0 0 0 0 0 0 -0.00226195 0 9.04779e-05 0 0 0.00226195 0 0 0 9.04779e-05</added_mass>
          <quadratic_damping>-0.565487 -1.32 -1.32 0 -7.128e-05 -7.128e-05</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="arm_upper">
        <volume>0.000188496</volume>
        <center_of_buoyancy>0.075 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 0.188496 0 0 0 0.0141372 0 0 0.188496 0 -0.0141372 0 0 0 0 0 0 0 0 0 -0.0141372 0 0.00141372 0 0 0.0141372 0 0 0 0.00141372</added_mass>
          <quadratic_damping>-0.565487 -3.3 -3.3 0 -0.00278437 -0.00278437</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="arm_forearm">
        <volume>0.000163363</volume>
        <center_of_buoyancy>0.065 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 0.163363 0 0 0 0.0106186 0 0 0.163363 0 -0.0106186 0 0 0 0 0 0 0 0 0 -0.0106186 0 0.000920277 0 0 0.0106186 0 0 0 0.000920277</added_mass>
          <quadratic_damping>-0.565487 -2.86 -2.86 0 -0.00157086 -0.00157086</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="arm_wrist">
        <volume>0.000125664</volume>
        <center_of_buoyancy>0.05 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 0.125664 0 0 0 0.00628319 0 0 0.125664 0 -0.00628319 0 0 0 0 0 0 0 0 0 -0.00628319 0 0.000418879 0 0 0.00628319 0 0 0 0.000418879</added_mass>
          <quadratic_damping>-0.565487 -2.2 -2.2 0 -0.00055 -0.00055</quadratic_damping>
        </hydrodynamic_model>
      </link>
    </plugin>
  </gazebo>
</robot>
