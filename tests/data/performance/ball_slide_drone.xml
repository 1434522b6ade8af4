<!-- A drone (free joint) with a ball-jointed pendulum arm ending in a slide and a hinge:
     MJCF ball -> Pinocchio Spherical, slide -> Prismatic, hinge about an odd axis. -->
<mujoco model="ball_slide_drone">
  <worldbody>
    <body name="frame" pos="0 0 1">
      <freejoint/>
      <inertial pos="0 0 0" mass="1.8" diaginertia="0.03 0.03 0.05"/>
      <body name="ball" pos="0 0 -0.05">
        <joint name="ball" type="ball"/>
        <inertial pos="0 0 -0.15" mass="0.25" diaginertia="0.002 0.002 0.0001"/>
        <body name="rod" pos="0 0 -0.3">
          <joint name="slide" type="slide" axis="0.6 0 0.8" range="-0.1 0.1"/>
          <inertial pos="0 0 -0.05" mass="0.1" diaginertia="0.0001 0.0001 0.00005"/>
          <body name="gripper" pos="0 0 -0.1">
            <joint name="hinge" type="hinge" axis="0.36 0.48 0.8" range="-1 1"/>
            <inertial pos="0.01 0 -0.02" mass="0.08" diaginertia="0.00004 0.00003 0.00002"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
