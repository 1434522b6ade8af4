<?xml version="1.0"?>
<!--
  uvms_rov_arm6: work-class ROV + 6-DoF heavy-duty hydraulic arm (vmpin bundled model).
  Frames: x forward, y port (left), z up. Units: SI (m, kg, kg m^2, rad).
  Vehicle: the RexROV of uuv_simulator (after the SF 30k work-class ROV; Berg 2012): its mass,
  inertia, volume, centre of buoyancy, 6x6 added mass and damping (src/vmpin/urdf/README.md).
  Arm: a scaled estimate written for vmpin, not a manufacturer's data: solid cylinders along
  the link x axis, I_axial = m r^2 / 2, I_transverse = m (3 r^2 + L^2) / 12, with strip-theory
  added mass, drag and buoyancy of the same cylinders (README).
  Hydrodynamics: the uuv_simulator plugin block at the end (Fossen-frame values, damping
  negative, as that simulator reads them; vmpin converts them, docs/hydrodynamics.md).
  The arm is mounted at the front-bottom corner through a fixed joint;
  Pinocchio merges arm_mount into rov_body.
-->
<robot name="uvms_rov_arm6">
  <material name="rov_yellow"><color rgba="0.95 0.75 0.10 1.0"/></material>
  <material name="arm_grey"><color rgba="0.55 0.57 0.60 1.0"/></material>
  <material name="joint_black"><color rgba="0.12 0.12 0.12 1.0"/></material>
  <material name="tool_orange"><color rgba="0.95 0.45 0.10 1.0"/></material>

  <!-- vehicle: RexROV, 1862.87 kg, drawn as its 2.6 x 1.5 x 1.6 m bounding box -->
  <link name="rov_body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1862.87"/>
      <inertia ixx="525.39" ixy="1.44" ixz="33.41" iyy="794.20" iyz="2.6" izz="691.23"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="2.6 1.5 1.6"/></geometry>
      <material name="rov_yellow"/>
    </visual>
  </link>

  <!-- arm mounting bracket: solid box 0.3 x 0.3 x 0.15 m, 12 kg -->
  <joint name="arm_mount_joint" type="fixed">
    <parent link="rov_body"/>
    <child link="arm_mount"/>
    <origin xyz="1.3 0 -0.8" rpy="0 0 0"/>
  </joint>
  <link name="arm_mount">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="12.0"/>
      <inertia ixx="0.1125" ixy="0" ixz="0" iyy="0.1125" iyz="0" izz="0.18"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.3 0.15"/></geometry>
      <material name="joint_black"/>
    </visual>
  </link>

  <!-- 1: shoulder yaw (azimuth), cylinder r 0.09 L 0.2, 18 kg -->
  <joint name="shoulder_yaw" type="revolute">
    <parent link="arm_mount"/>
    <child link="shoulder_yaw_link"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="800" velocity="0.8"/>
  </joint>
  <link name="shoulder_yaw_link">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="18.0"/>
      <inertia ixx="0.0729" ixy="0" ixz="0" iyy="0.09645" iyz="0" izz="0.09645"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.09" length="0.2"/></geometry>
      <material name="joint_black"/>
    </visual>
  </link>

  <!-- 2: shoulder pitch, upper arm cylinder r 0.07 L 0.75, 15 kg -->
  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder_yaw_link"/>
    <child link="upper_arm"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.5" effort="1000" velocity="0.8"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.375 0 0" rpy="0 0 0"/>
      <mass value="15.0"/>
      <inertia ixx="0.03675" ixy="0" ixz="0" iyy="0.7215" iyz="0" izz="0.7215"/>
    </inertial>
    <visual>
      <origin xyz="0.375 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.07" length="0.75"/></geometry>
      <material name="arm_grey"/>
    </visual>
  </link>

  <!-- 3: elbow pitch, forearm cylinder r 0.06 L 0.6, 12 kg -->
  <joint name="elbow_pitch" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.75 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="0.5" effort="700" velocity="0.9"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.3 0 0" rpy="0 0 0"/>
      <mass value="12.0"/>
      <inertia ixx="0.0216" ixy="0" ixz="0" iyy="0.3708" iyz="0" izz="0.3708"/>
    </inertial>
    <visual>
      <origin xyz="0.3 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.6"/></geometry>
      <material name="arm_grey"/>
    </visual>
  </link>

  <!-- 4: wrist roll, cylinder r 0.055 L 0.15, 7 kg -->
  <joint name="wrist_roll" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_roll_link"/>
    <origin xyz="0.6 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="200" velocity="1.2"/>
  </joint>
  <link name="wrist_roll_link">
    <inertial>
      <origin xyz="0.075 0 0" rpy="0 0 0"/>
      <mass value="7.0"/>
      <inertia ixx="0.0105875" ixy="0" ixz="0" iyy="0.0184188" iyz="0" izz="0.0184188"/>
    </inertial>
    <visual>
      <origin xyz="0.075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.15"/></geometry>
      <material name="joint_black"/>
    </visual>
  </link>

  <!-- 5: wrist pitch, cylinder r 0.05 L 0.15, 6 kg -->
  <joint name="wrist_pitch" type="revolute">
    <parent link="wrist_roll_link"/>
    <child link="wrist_pitch_link"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="250" velocity="1.2"/>
  </joint>
  <link name="wrist_pitch_link">
    <inertial>
      <origin xyz="0.075 0 0" rpy="0 0 0"/>
      <mass value="6.0"/>
      <inertia ixx="0.0075" ixy="0" ixz="0" iyy="0.015" iyz="0" izz="0.015"/>
    </inertial>
    <visual>
      <origin xyz="0.075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.15"/></geometry>
      <material name="arm_grey"/>
    </visual>
  </link>

  <!-- 6: tool roll, gripper cylinder r 0.045 L 0.2, 5 kg -->
  <joint name="tool_roll" type="revolute">
    <parent link="wrist_pitch_link"/>
    <child link="gripper"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="100" velocity="1.5"/>
  </joint>
  <link name="gripper">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.0050625" ixy="0" ixz="0" iyy="0.0191979" iyz="0" izz="0.0191979"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.2"/></geometry>
      <material name="tool_orange"/>
    </visual>
  </link>
  <!-- Hydrodynamics and hydrostatics, uuv_simulator's UnderwaterObjectPlugin format.
       rov_body: RexROV (uuv_descriptions/urdf/rexrov.gazebo.xacro), Fossen frame; its added mass
       is given there with A[2][5] = 10.774 and A[5][2] = 10.775: both are 10.7745 here.
       Arm links: strip-theory cylinders at the link origin, rho = 1028 (README). -->
  <gazebo>
    <plugin name="uuv_plugin" filename="libuuv_underwater_object_ros_plugin.so">
      <fluid_density>1028.0</fluid_density>
      <link name="rov_body">
        <neutrally_buoyant>0</neutrally_buoyant>
        <volume>1.83826</volume>
        <box><width>1.5</width><length>2.6</length><height>1.6</height></box>
        <center_of_buoyancy>0.0 0.0 0.3</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>
             779.79 -6.8773 -103.32  8.5426 -165.54 -7.8033
            -6.8773    1222   51.29  409.44 -5.8488  62.726
            -103.32   51.29  3659.9  6.1112 -386.42 10.7745
             8.5426  409.44  6.1112   534.9 -10.027  21.019
            -165.54 -5.8488 -386.42 -10.027  842.69 -1.1162
            -7.8033  62.726 10.7745  21.019 -1.1162  224.32
          </added_mass>
          <linear_damping>-74.82 -69.48 -728.4 -268.8 -309.77 -105</linear_damping>
          <quadratic_damping>-748.22 -992.53 -1821.01 -672 -774.44 -523.27</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="shoulder_yaw_link">
        <volume>0.00508938</volume>
        <center_of_buoyancy>0.1 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 5.23188 0 0 0 0.523188 0 0 5.23188 0 -0.523188 0 0 0 0 0 0 0 0 0 -0.523188 0 0.0697584 0 0 0.523188 0 0 0 0.0697584</added_mass>
          <quadratic_damping>-11.7717 -20.3544 -20.3544 0 -0.0407088 -0.0407088</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="upper_arm">
        <volume>0.0115454</volume>
        <center_of_buoyancy>0.375 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 11.8686 0 0 0 4.45073 0 0 11.8686 0 -4.45073 0 0 0 0 0 0 0 0 0 -4.45073 0 2.22537 0 0 4.45073 0 0 0 2.22537</added_mass>
          <quadratic_damping>-7.12117 -59.367 -59.367 0 -6.26136 -6.26136</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="forearm">
        <volume>0.00678584</volume>
        <center_of_buoyancy>0.3 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 6.97584 0 0 0 2.09275 0 0 6.97584 0 -2.09275 0 0 0 0 0 0 0 0 0 -2.09275 0 0.837101 0 0 2.09275 0 0 0 0.837101</added_mass>
          <quadratic_damping>-5.23188 -40.7088 -40.7088 0 -2.19828 -2.19828</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="wrist_roll_link">
        <volume>0.0014255</volume>
        <center_of_buoyancy>0.075 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 1.46541 0 0 0 0.109906 0 0 1.46541 0 -0.109906 0 0 0 0 0 0 0 0 0 -0.109906 0 0.0109906 0 0 0.109906 0 0 0 0.0109906</added_mass>
          <quadratic_damping>-4.39623 -9.3291 -9.3291 0 -0.00787143 -0.00787143</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="wrist_pitch_link">
        <volume>0.0011781</volume>
        <center_of_buoyancy>0.075 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 1.21108 0 0 0 0.0908313 0 0 1.21108 0 -0.0908313 0 0 0 0 0 0 0 0 0 -0.0908313 0 0.00908313 0 0 0.0908313 0 0 0 0.00908313</added_mass>
          <quadratic_damping>-3.63325 -8.481 -8.481 0 -0.00715584 -0.00715584</quadratic_damping>
        </hydrodynamic_model>
      </link>
      <link name="gripper">
        <volume>0.00127235</volume>
        <center_of_buoyancy>0.1 0 0</center_of_buoyancy>
        <hydrodynamic_model>
          <type>fossen</type>
          <added_mass>0 0 0 0 0 0 0 1.30797 0 0 0 0.130797 0 0 1.30797 0 -0.130797 0 0 0 0 0 0 0 0 0 -0.130797 0 0.0174396 0 0 0.130797 0 0 0 0.0174396</added_mass>
          <quadratic_damping>-2.94293 -10.1772 -10.1772 0 -0.0203544 -0.0203544</quadratic_damping>
        </hydrodynamic_model>
      </link>
    </plugin>
  </gazebo>
</robot>
