<!-- <include>: the arm is in include_part.xml. Written for vmpin's tests (MuJoCo compiles it; vmpin must agree with mj_fullM and qfrc_bias). -->
<mujoco model='include'><include file='include_part.xml'/></mujoco>
