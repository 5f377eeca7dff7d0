<?xml version="1.0"?>
<!-- A 6-DOF arm with a spherical wrist, written the ROS way: meshes by package://
     and by a path relative to this file. Used by test/robot (package paths, FK,
     tracking through a joint limit: with j1 limited to +-1 rad, no other IK branch
     reaches a pose that needs j1 beyond its limit). -->
<robot name="test_arm">
  <link name="base"><collision><origin xyz="0 0 0.025"/><geometry><box size="0.1 0.1 0.05"/></geometry></collision></link>
  <link name="link1"/>
  <link name="link2">
    <collision><origin xyz="0 0 0" rpy="0 1.5707963 0"/><geometry><mesh filename="package://test_arm_description/meshes/link.stl" scale="1 1 1.5"/></geometry></collision>
  </link>
  <link name="link3">
    <collision><origin xyz="0 0 0" rpy="0 1.5707963 0"/><geometry><mesh filename="../meshes/link.stl"/></geometry></collision>
  </link>
  <link name="link4"/>
  <link name="link5"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
  <link name="link6"><collision><origin xyz="0.03 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.02" length="0.06"/></geometry></collision></link>
  <link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="link1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-1.0" upper="1.0" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0.05"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" effort="1" velocity="1"/></joint>
  <joint name="j4" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="0.3 0 0"/><axis xyz="1 0 0"/><limit lower="-3.0" upper="3.0" effort="1" velocity="1"/></joint>
  <joint name="j5" type="revolute"><parent link="link4"/><child link="link5"/><origin xyz="0 0 0" rpy="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-2.0" upper="2.0" effort="1" velocity="1"/></joint>
  <joint name="j6" type="continuous"><parent link="link5"/><child link="link6"/><origin xyz="0 0 0"/><axis xyz="1 0 0"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="link6"/><child link="tool"/><origin xyz="0.1 0 0" rpy="0.2 0 0"/></joint>
</robot>
