<?xml version="1.0"?>
<!-- A xacro template named .urdf: its substitutions give it away. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="two_arms">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 ${height}"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
