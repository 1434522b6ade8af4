<mujoco><worldbody/></mujoco>
