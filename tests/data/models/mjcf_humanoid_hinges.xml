<!-- A small humanoid in the style of MuJoCo's model sets: a free-floating torso, hips with three
     hinges each and shoulders with two (Pinocchio parses each into one JointModelComposite), a
     ball-jointed head, hinges anchored off the body origin, a default class and childclass.
     Written for vmpin's tests. -->
<mujoco model="mjcf_humanoid_hinges">
  <compiler angle="radian"/>
  <default>
    <joint type="hinge" armature="0.02" damping="1"/>
    <default class="limb">
      <geom type="capsule" size="0.04" density="1000"/>
    </default>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <light pos="0 0 3"/>
    <body name="torso" pos="0 0 1.2">
      <freejoint name="root"/>
      <inertial pos="0 0 0.05" mass="12" diaginertia="0.45 0.40 0.15"/>
      <body name="head" pos="0 0 0.35">
        <joint name="neck" type="ball"/>
        <inertial pos="0 0 0.08" mass="3" diaginertia="0.02 0.02 0.015"/>
      </body>
      <body name="left_thigh" pos="0 0.1 -0.25" childclass="limb">
        <joint name="left_hip_x" axis="1 0 0"/>
        <joint name="left_hip_z" axis="0 0 1" pos="0 0 0.02"/>
        <joint name="left_hip_y" axis="0 1 0"/>
        <geom fromto="0 0 0 0 0.01 -0.4"/>
        <body name="left_shin" pos="0 0.01 -0.42">
          <joint name="left_knee" axis="0 -1 0" pos="0 0 0.02"/>
          <inertial pos="0 0 -0.2" mass="2.5" diaginertia="0.04 0.04 0.004"/>
        </body>
      </body>
      <body name="right_thigh" pos="0 -0.1 -0.25" childclass="limb">
        <joint name="right_hip_x" axis="-1 0 0"/>
        <joint name="right_hip_z" axis="0 0 -1" pos="0 0 0.02"/>
        <joint name="right_hip_y" axis="0 1 0"/>
        <geom fromto="0 0 0 0 -0.01 -0.4"/>
        <body name="right_shin" pos="0 -0.01 -0.42">
          <joint name="right_knee" axis="0 -1 0" pos="0 0 0.02"/>
          <inertial pos="0 0 -0.2" mass="2.5" diaginertia="0.04 0.04 0.004"/>
        </body>
      </body>
      <body name="left_upper_arm" pos="0 0.2 0.2" euler="0.3 0 0">
        <joint name="left_shoulder1" axis="2 1 1"/>
        <joint name="left_shoulder2" axis="0 -1 1"/>
        <inertial pos="0 0.12 -0.05" mass="1.5" fullinertia="0.012 0.004 0.012 0.001 0 0.002"/>
        <body name="left_lower_arm" pos="0 0.25 -0.1">
          <joint name="left_elbow" axis="0 -1 1" pos="0 -0.02 0"/>
          <inertial pos="0 0.1 0" mass="1" diaginertia="0.006 0.002 0.006"/>
        </body>
      </body>
      <body name="right_upper_arm" pos="0 -0.2 0.2" quat="0.98 -0.2 0 0">
        <joint name="right_shoulder1" axis="2 -1 1"/>
        <joint name="right_shoulder2" axis="0 1 1"/>
        <inertial pos="0 -0.12 -0.05" mass="1.5" diaginertia="0.012 0.004 0.012"/>
      </body>
    </body>
  </worldbody>
</mujoco>
