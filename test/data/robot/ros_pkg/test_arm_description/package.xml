<?xml version="1.0"?>
<!-- A minimal ROS package layout for regrip's URDF loading tests (package:// paths). -->
<package format="2">
  <name>test_arm_description</name>
  <version>0.0.1</version>
  <description>A 6-DOF test arm with a spherical wrist, for regrip's tests.</description>
  <maintainer email="dev@regrip.invalid">regrip</maintainer>
  <license>BSD</license>
</package>
