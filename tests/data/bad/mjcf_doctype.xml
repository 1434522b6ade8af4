<?xml version="1.0"?>
<!DOCTYPE mujoco [ <!ENTITY x "x"> ]>
<mujoco model="m">
  <worldbody>
    <body name="hull" pos="0 0 0">
      <freejoint/>
      
    </body>
  </worldbody>
</mujoco>
