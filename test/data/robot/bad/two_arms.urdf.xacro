<?xml version="1.0"?>
<!-- A xacro template, as MoveIt-style descriptions ship them: not a URDF until expanded. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="two_arms">
  <xacro:property name="reach" value="0.4"/>
  <xacro:macro name="arm" params="side">
    <link name="${side}_link"/>
  </xacro:macro>
  <link name="base"/>
  <xacro:arm side="left"/>
</robot>
