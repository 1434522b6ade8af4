<mujoco model="m">
  <worldbody>
    <body name="hull" pos="0 0 0">
      <freejoint/>
      <geom type="sphere" size="0.1" pos="0 0 1e15"/>
    </body>
  </worldbody>
</mujoco>
