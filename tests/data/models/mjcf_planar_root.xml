<!-- A planar runner in the style of MuJoCo's cheetah and hopper: the torso moves on two slides
     and a hinge of its own (no free joint; Pinocchio parses the three into one composite joint).
     Written for vmpin's tests. -->
<mujoco model="mjcf_planar_root">
  <compiler angle="degree"/>
  <worldbody>
    <geom name="ground" type="plane" size="10 10 0.1"/>
    <body name="torso" pos="0 0 0.7">
      <joint name="rootx" type="slide" axis="1 0 0"/>
      <joint name="rootz" type="slide" axis="0 0 1"/>
      <joint name="rooty" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 0" mass="6" diaginertia="0.05 0.4 0.4"/>
      <body name="back_thigh" pos="-0.4 0 0">
        <joint name="bthigh" type="hinge" axis="0 1 0" range="-30 60"/>
        <geom type="capsule" fromto="0 0 0 0.1 0 -0.25" size="0.045"/>
        <body name="back_shin" pos="0.1 0 -0.25">
          <joint name="bshin" type="hinge" axis="0 1 0" range="-45 45"/>
          <inertial pos="0 0 -0.1" mass="0.8" diaginertia="0.004 0.004 0.001"/>
        </body>
      </body>
      <body name="front_thigh" pos="0.4 0 0">
        <joint name="fthigh" type="hinge" axis="0 1 0" range="-60 40"/>
        <geom type="capsule" fromto="0 0 0 -0.1 0 -0.22" size="0.045"/>
      </body>
    </body>
  </worldbody>
</mujoco>
