<?xml version="1.0"?>
<package format="3">
  <!-- Named unlike its folder (pr2_twin), as packages in a workspace often are:
       package://regrip_pr2_twin_description/... is found by this name. -->
  <name>regrip_pr2_twin_description</name>
  <version>0.1.0</version>
  <description>The mesh twin of regrip's pr2_arms robot, as a ROS description package (regrip tests).</description>
  <maintainer email="regrip@example.org">regrip</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <export/>
</package>
