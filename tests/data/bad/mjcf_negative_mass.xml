<mujoco model="m">
  <worldbody>
    <body name="hull" pos="0 0 0">
      <freejoint/>
      <inertial pos="0 0 0" mass="-5" diaginertia="1 1 1"/>
    </body>
  </worldbody>
</mujoco>
