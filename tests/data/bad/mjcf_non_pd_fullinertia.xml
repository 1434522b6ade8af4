<mujoco model="m">
  <worldbody>
    <body name="hull" pos="0 0 0">
      <freejoint/>
      <inertial pos="0 0 0" mass="5" fullinertia="1 1 1 2 0 0"/>
    </body>
  </worldbody>
</mujoco>
