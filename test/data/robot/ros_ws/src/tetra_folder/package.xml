<?xml version="1.0"?>
<!-- A ROS package whose name (package.xml) is not its folder's name, as in many
     workspaces: package:// must find it by <name> (regrip's robot-loading tests). -->
<package format="3">
  <name>tetra_description</name>
  <version>0.0.1</version>
  <description>One link with a tetrahedron collision mesh.</description>
  <maintainer email="dev@regrip.invalid">regrip</maintainer>
  <license>BSD</license>
</package>
