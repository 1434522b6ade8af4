<!-- A terrain scene: a height field under a free-floating box robot. Pinocchio's MJCF parser
     refused height fields; MuJoCo's compiler reads it. Written for vmpin's tests. -->
<mujoco model="mjcf_height_field">
  <asset>
    <hfield name="terrain" nrow="3" ncol="3" size="5 5 0.5 0.1"/>
  </asset>
  <worldbody>
    <geom type="hfield" hfield="terrain"/>
    <body name="box" pos="0 0 1">
      <freejoint/>
      <inertial pos="0 0 0" mass="2" diaginertia="0.02 0.02 0.02"/>
    </body>
  </worldbody>
</mujoco>
