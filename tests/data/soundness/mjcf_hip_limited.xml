<!-- A torso on a free joint with one leg whose hip has three hinges in one body (x, z, y through
     the body origin; Pinocchio parses them as one composite joint, vmpin splits it with massless
     bodies between) and no armature; hip_z is limited to +-1.2 rad, short of the gimbal lock at
     +-pi/2 where the x and y hinges align: M is regular. Written for vmpin's tests. -->
<mujoco model="mjcf_hip_limited">
  <compiler angle="radian"/>
  <worldbody>
    <body name="torso" pos="0 0 1">
      <freejoint name="root"/>
      <inertial pos="0 0 0.05" mass="10" diaginertia="0.4 0.35 0.12"/>
      <body name="thigh" pos="0 0.1 -0.2">
        <joint name="hip_x" type="hinge" axis="1 0 0"/>
        <joint name="hip_z" type="hinge" axis="0 0 1" limited="true" range="-1.2 1.2"/>
        <joint name="hip_y" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 -0.2" mass="3" diaginertia="0.05 0.05 0.006"/>
        <body name="shin" pos="0 0 -0.42">
          <joint name="knee" type="hinge" axis="0 -1 0" range="-2.5 0"/>
          <inertial pos="0 0 -0.2" mass="2" diaginertia="0.03 0.03 0.003"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
