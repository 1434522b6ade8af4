<!-- A fixed-base three-joint arm as MuJoCo model sets ship it: no <freejoint/>, a base body
     welded to the world, degrees for angles (MuJoCo's default), a joint anchored off the body
     origin, and a capsule whose inertia MuJoCo derives from its geometry. Written for vmpin's tests. -->
<mujoco model="mjcf_arm_no_freejoint">
  <compiler angle="degree"/>
  <default>
    <joint damping="0.1" armature="0.01"/>
    <geom density="2700"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1"/>
    <body name="base" pos="0 0 0.05">
      <inertial pos="0 0 0.02" mass="3.0" diaginertia="0.012 0.012 0.018"/>
      <geom type="cylinder" size="0.08 0.04"/>
      <body name="shoulder" pos="0 0 0.08">
        <joint name="yaw" type="hinge" axis="0 0 1" range="-170 170"/>
        <inertial pos="0 0 0.06" mass="1.2" diaginertia="0.004 0.004 0.002"/>
        <body name="upper_arm" pos="0 0 0.12" euler="0 0 15">
          <joint name="pitch" type="hinge" axis="0 1 0" range="-120 120"/>
          <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03"/>
          <body name="forearm" pos="0.3 0 0" quat="0.9659 0 0.2588 0">
            <joint name="elbow" type="hinge" axis="0 1 0" pos="0.01 0 0" range="-150 150"/>
            <inertial pos="0.12 0 0" mass="0.6" fullinertia="0.0008 0.004 0.004 0.0001 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="yaw" gear="50"/>
  </actuator>
</mujoco>
