<?xml version="1.0"?>
<!-- Test robot (test/robot/held_joints_test.cpp, srdf_test.cpp): a base, a prismatic
     torso lift (z, 0 to 0.3 m), a head pan joint, and two planar 2-link arms on the
     torso whose joints turn about z. Distances chosen for hand computation:
     torso joint 0.5 m above the base, shoulders at (0, +-0.2, 0.1) on the torso,
     upper arm 0.3 m, forearm to tool 0.25 m. The upper arm's box overlaps the torso
     near the shoulder and the forearm's box overlaps the upper arm at the elbow
     (adjacent pairs that always touch). Soft limits: r_elbow_joint's
     safety_controller narrows [-2.5, 2.5] to [-1, 1]; l_elbow_joint's gives only
     k_velocity (no soft limit); l_shoulder_joint's soft_upper_limit 3 lies beyond
     its limit 2 (soft limits never widen). -->
<robot name="torso_arms">
  <link name="base_link">
    <collision><geometry><box size="0.4 0.4 0.2"/></geometry></collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/><child link="torso_link"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.3" effort="100" velocity="0.1"/>
  </joint>
  <link name="torso_link">
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.1 0.42 0.2"/></geometry></collision>
  </link>
  <joint name="head_pan_joint" type="revolute">
    <parent link="torso_link"/><child link="head_link"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <link name="head_link">
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>

  <joint name="l_shoulder_joint" type="revolute">
    <parent link="torso_link"/><child link="l_upper_link"/>
    <origin xyz="0 0.2 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
    <safety_controller soft_lower_limit="-1.9" soft_upper_limit="3" k_position="100" k_velocity="10"/>
  </joint>
  <link name="l_upper_link">
    <collision><origin xyz="0.135 0 0"/><geometry><box size="0.33 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="l_elbow_joint" type="revolute">
    <parent link="l_upper_link"/><child link="l_forearm_link"/>
    <origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
    <safety_controller k_velocity="10"/>
  </joint>
  <link name="l_forearm_link">
    <collision><origin xyz="0.1 0 0"/><geometry><box size="0.25 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="l_tool_joint" type="fixed">
    <parent link="l_forearm_link"/><child link="l_tool"/>
    <origin xyz="0.25 0 0"/>
  </joint>
  <link name="l_tool"/>

  <joint name="r_shoulder_joint" type="revolute">
    <parent link="torso_link"/><child link="r_upper_link"/>
    <origin xyz="0 -0.2 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <link name="r_upper_link">
    <collision><origin xyz="0.135 0 0"/><geometry><box size="0.33 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="r_elbow_joint" type="revolute">
    <parent link="r_upper_link"/><child link="r_forearm_link"/>
    <origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
    <safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="100" k_velocity="10"/>
  </joint>
  <link name="r_forearm_link">
    <collision><origin xyz="0.1 0 0"/><geometry><box size="0.25 0.04 0.04"/></geometry></collision>
  </link>
  <joint name="r_tool_joint" type="fixed">
    <parent link="r_forearm_link"/><child link="r_tool"/>
    <origin xyz="0.25 0 0"/>
  </joint>
  <link name="r_tool"/>
</robot>
