<?xml version="1.0"?>
<!-- A ROS package manifest for vmpin's xacro tests (hand-written). -->
<package format="3"><name>vmpin_arm_description</name><version>0.0.1</version><description>test</description>
<maintainer email="none@example.com">vmpin</maintainer><license>BSD</license></package>
