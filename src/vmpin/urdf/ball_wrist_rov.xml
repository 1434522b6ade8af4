<!--
  ball_wrist_rov: small inspection-class ROV with a 3-hinge + ball-wrist arm
  (vmpin bundled model, MJCF / MuJoCo XML).
  Frames: x forward, y left, z up. Units: SI (m, kg, kg m^2, rad).
  All numbers are a scaled estimate written for vmpin (an ROV in the 10 kg class with a
  compact electric arm of a few hundred grams per link), not a datasheet:
    - vehicle: solid box 0.46 x 0.34 x 0.25 m, 11 kg, Ixx = m(y^2+z^2)/12 etc.,
      centre of mass 0.02 m below the geometric centre;
    - arm links: solid cylinders along x, I_axial = m r^2/2, I_transverse = m(3r^2+L^2)/12;
    - gripper: solid box 0.06 x 0.04 x 0.02 m, 0.1 kg, welded to the wrist (no joint).
  Every body has an explicit <inertial>; inertiafromgeom="false" so geoms (display only,
  no contacts) never contribute mass. The wrist inertial frame is rotated 30 deg about y
  (quat) so the ball joint sees a non-diagonal inertia.
  Velocity conventions: MuJoCo's free joint qvel is [linear velocity in the world frame,
  angular velocity in the body frame]; Pinocchio's is the body twist [linear; angular],
  both in the body frame. They coincide at identity orientation, which is why the root
  body sits at the origin with no rotation.
-->
<mujoco model="ball_wrist_rov">
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <option gravity="0 0 -9.81" timestep="0.002"/>
  <default>
    <geom contype="0" conaffinity="0"/>
  </default>
  <worldbody>
    <light name="sun" pos="0 0 3" dir="0 0 -1"/>
    <body name="rov" pos="0 0 0">
      <freejoint name="rov_free"/>
      <inertial pos="0 0 -0.02" mass="11.0" diaginertia="0.163258 0.251258 0.299933"/>
      <geom name="rov_hull" type="box" size="0.23 0.17 0.125" rgba="0.95 0.75 0.10 1"/>
      <body name="arm_base" pos="0.25 0 -0.1">
        <joint name="shoulder_yaw" type="hinge" axis="0 0 1" range="-3.0 3.0"/>
        <inertial pos="0.03 0 0" mass="0.35" diaginertia="0.000109375 0.000159688 0.000159688"/>
        <geom name="arm_base_geom" type="capsule" fromto="0 0 0 0.06 0 0" size="0.025" rgba="0.12 0.12 0.12 1"/>
        <body name="upper_arm" pos="0.06 0 0">
          <joint name="shoulder_pitch" type="hinge" axis="0 1 0" range="-1.6 1.6"/>
          <inertial pos="0.075 0 0" mass="0.3" diaginertia="6e-05 0.0005925 0.0005925"/>
          <geom name="upper_arm_geom" type="capsule" fromto="0 0 0 0.15 0 0" size="0.02" rgba="0.55 0.57 0.60 1"/>
          <body name="forearm" pos="0.15 0 0">
            <joint name="elbow_pitch" type="hinge" axis="0 1 0" range="-2.5 2.5"/>
            <inertial pos="0.065 0 0" mass="0.25" diaginertia="5e-05 0.000377083 0.000377083"/>
            <geom name="forearm_geom" type="capsule" fromto="0 0 0 0.13 0 0" size="0.02" rgba="0.55 0.57 0.60 1"/>
            <body name="wrist" pos="0.13 0 0">
              <joint name="wrist_ball" type="ball"/>
              <inertial pos="0.04 0.005 0.003" quat="0.96592583 0 0.25881905 0" mass="0.2"
                        diaginertia="4e-05 0.000126667 0.000126667"/>
              <geom name="wrist_geom" type="capsule" fromto="0 0 0 0.08 0 0" size="0.02" rgba="0.12 0.12 0.12 1"/>
              <body name="gripper" pos="0.08 0 0">
                <inertial pos="0.03 0 0" mass="0.1" diaginertia="1.66667e-05 3.33333e-05 4.33333e-05"/>
                <geom name="gripper_geom" type="box" pos="0.03 0 0" size="0.03 0.02 0.01" rgba="0.95 0.45 0.10 1"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
