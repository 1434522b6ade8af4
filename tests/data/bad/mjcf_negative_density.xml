<mujoco model="m">
  <worldbody>
    <body name="hull" pos="0 0 0">
      <freejoint/>
      <geom type="box" size="1 1 1" density="-1000"/>
    </body>
  </worldbody>
</mujoco>
