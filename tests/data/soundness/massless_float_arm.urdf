<?xml version="1.0"?>
<!-- An ROV with a one-joint arm carrying a float: a link without mass of its own (no <inertial>)
     whose inertia in water is all added mass (given to vmpin.load as a hydrodynamics dict by the
     tests). In vacuum M is singular along 'float_joint'; in water it depends on the float's added
     mass. Written for vmpin's tests. -->
<robot name="massless_float_arm">
  <link name="hull"><inertial><origin xyz="0 0 0"/><mass value="40"/><inertia ixx="2.1" ixy="0" ixz="0" iyy="3.3" iyz="0" izz="3.9"/></inertial></link>
  <link name="boom"><inertial><origin xyz="0.25 0 0"/><mass value="2"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.042" iyz="0" izz="0.042"/></inertial></link>
  <link name="float"/>
  <joint name="boom_joint" type="revolute"><parent link="hull"/><child link="boom"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" effort="50" velocity="1"/></joint>
  <joint name="float_joint" type="revolute"><parent link="boom"/><child link="float"/><origin xyz="0.5 0 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="5" velocity="1"/></joint>
</robot>
