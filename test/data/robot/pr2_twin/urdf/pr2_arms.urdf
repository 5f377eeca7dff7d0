<?xml version="1.0"?>
<!-- The mesh twin of pr2_arms.urdf, written by `regrip robot export-meshes` (robot/mesh_export.hpp): its collision primitives as circumscribed STL meshes, chord tolerance 0.2 mm, flat edges at most 30 mm, 30136 triangles in all. Links, frames and joints are the original's. -->
<!-- pr2_arms: our own PR2-class dual-arm robot (regrip, docs/robot.md).
     Kinematics and joint limits of the PR2's arms (pr2_description): shoulder pan (z),
     lift (y) at +0.1 m, upper-arm roll (x), elbow flex (y) at +0.4 m, forearm roll (x,
     continuous), wrist flex (y) at +0.321 m, wrist roll (x, continuous); shoulders at
     y = +-0.188 m on the torso. The torso lift is fixed at 0.15 m and the head is fixed.
     Collision bodies are simplified: boxes for the base, torso, head, palms and fingers;
     capsules (a cylinder and two end spheres each, since URDF has no capsule) for the
     upper arms and forearms; spheres at the shoulder lift, elbow and wrist.
     Grippers are parallel jaws: each finger slides along the palm's y axis (the left
     finger's joint value is half the opening, the right finger mimics it); the tool
     frame lies between the fingertips, 0.18 m from the wrist roll axis, x pointing out
     of the palm (the approach direction), y the closing direction.
     Generated once by a small script; keep the two arms mirror images when editing. -->
<robot name="pr2_arms">
  <!-- root, on the floor -->
  <link name="base_footprint"/>
  <link name="base_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/base_link.stl"/></geometry></collision>
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/>
    <origin xyz="0 0 0.051" rpy="0 0 0"/>
  </joint>
  <!-- The torso lift is the PR2's prismatic joint (its origin at the bottom of its travel,
       0.889675 - 0.15 m), held at 0.15 m by config/groups.yaml (held_joints): the same
       geometry as pr2_arms' fixed torso. Its soft limits are the PR2's. -->
  <link name="torso_lift_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/torso_lift_link.stl"/></geometry></collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/><child link="torso_lift_link"/>
    <origin xyz="-0.05 0 0.739675" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.33" effort="10000" velocity="0.013"/>
    <safety_controller k_position="100" k_velocity="2000000" soft_lower_limit="0.0115" soft_upper_limit="0.325"/>
  </joint>
  <link name="head_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/head_link.stl"/></geometry></collision>
  </link>
  <joint name="head_joint" type="fixed">
    <parent link="torso_lift_link"/><child link="head_link"/>
    <origin xyz="-0.01707 0 0.38145" rpy="0 0 0"/>
  </joint>
  <!-- ============ left arm ============ -->
  <link name="l_shoulder_pan_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/l_shoulder_pan_link.stl"/></geometry></collision>
  </link>
  <joint name="l_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/><child link="l_shoulder_pan_link"/>
    <origin xyz="0 0.188 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.714602" upper="2.285398" effort="30" velocity="3.48"/>
  </joint>
  <link name="l_shoulder_lift_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/l_shoulder_lift_link.stl"/></geometry></collision>
  </link>
  <joint name="l_shoulder_lift_joint" type="revolute">
    <parent link="l_shoulder_pan_link"/><child link="l_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="1.396263" effort="30" velocity="3.47"/>
  </joint>
  <link name="l_upper_arm_roll_link"/>
  <joint name="l_upper_arm_roll_joint" type="revolute">
    <parent link="l_shoulder_lift_link"/><child link="l_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="3.9" effort="30" velocity="5.45"/>
  </joint>
  <link name="l_upper_arm_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/l_upper_arm_link.stl"/></geometry></collision>
  </link>
  <joint name="l_upper_arm_joint" type="fixed">
    <parent link="l_upper_arm_roll_link"/><child link="l_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_elbow_flex_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/l_elbow_flex_link.stl"/></geometry></collision>
  </link>
  <joint name="l_elbow_flex_joint" type="revolute">
    <parent link="l_upper_arm_link"/><child link="l_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.321287" upper="0.0" effort="30" velocity="5.5"/>
  </joint>
  <link name="l_forearm_roll_link"/>
  <joint name="l_forearm_roll_joint" type="continuous">
    <parent link="l_elbow_flex_link"/><child link="l_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="l_forearm_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/l_forearm_link.stl"/></geometry></collision>
  </link>
  <joint name="l_forearm_joint" type="fixed">
    <parent link="l_forearm_roll_link"/><child link="l_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_wrist_flex_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/l_wrist_flex_link.stl"/></geometry></collision>
  </link>
  <joint name="l_wrist_flex_joint" type="revolute">
    <parent link="l_forearm_link"/><child link="l_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0.0" effort="10" velocity="5.13"/>
  </joint>
  <link name="l_wrist_roll_link"/>
  <joint name="l_wrist_roll_joint" type="continuous">
    <parent link="l_wrist_flex_link"/><child link="l_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="l_gripper_palm_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/l_gripper_palm_link.stl"/></geometry></collision>
  </link>
  <joint name="l_gripper_palm_joint" type="fixed">
    <parent link="l_wrist_roll_link"/><child link="l_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_gripper_l_finger_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/l_gripper_l_finger_link.stl"/></geometry></collision>
  </link>
  <joint name="l_gripper_l_finger_joint" type="prismatic">
    <parent link="l_gripper_palm_link"/><child link="l_gripper_l_finger_link"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.045" effort="100" velocity="0.2"/>
  </joint>
  <link name="l_gripper_r_finger_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/l_gripper_r_finger_link.stl"/></geometry></collision>
  </link>
  <joint name="l_gripper_r_finger_joint" type="prismatic">
    <parent link="l_gripper_palm_link"/><child link="l_gripper_r_finger_link"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.045" effort="100" velocity="0.2"/>
    <mimic joint="l_gripper_l_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <!-- between the fingertips -->
  <link name="l_gripper_tool_frame"/>
  <joint name="l_gripper_tool_joint" type="fixed">
    <parent link="l_gripper_palm_link"/><child link="l_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
  <!-- ============ right arm ============ -->
  <link name="r_shoulder_pan_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/r_shoulder_pan_link.stl"/></geometry></collision>
  </link>
  <joint name="r_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/><child link="r_shoulder_pan_link"/>
    <origin xyz="0 -0.188 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.285398" upper="0.714602" effort="30" velocity="3.48"/>
  </joint>
  <link name="r_shoulder_lift_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/r_shoulder_lift_link.stl"/></geometry></collision>
  </link>
  <joint name="r_shoulder_lift_joint" type="revolute">
    <parent link="r_shoulder_pan_link"/><child link="r_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="1.396263" effort="30" velocity="3.47"/>
  </joint>
  <link name="r_upper_arm_roll_link"/>
  <joint name="r_upper_arm_roll_joint" type="revolute">
    <parent link="r_shoulder_lift_link"/><child link="r_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.9" upper="0.8" effort="30" velocity="5.45"/>
  </joint>
  <link name="r_upper_arm_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/r_upper_arm_link.stl"/></geometry></collision>
  </link>
  <joint name="r_upper_arm_joint" type="fixed">
    <parent link="r_upper_arm_roll_link"/><child link="r_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_elbow_flex_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/r_elbow_flex_link.stl"/></geometry></collision>
  </link>
  <joint name="r_elbow_flex_joint" type="revolute">
    <parent link="r_upper_arm_link"/><child link="r_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.321287" upper="0.0" effort="30" velocity="5.5"/>
  </joint>
  <link name="r_forearm_roll_link"/>
  <joint name="r_forearm_roll_joint" type="continuous">
    <parent link="r_elbow_flex_link"/><child link="r_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="r_forearm_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/r_forearm_link.stl"/></geometry></collision>
  </link>
  <joint name="r_forearm_joint" type="fixed">
    <parent link="r_forearm_roll_link"/><child link="r_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_wrist_flex_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/r_wrist_flex_link.stl"/></geometry></collision>
  </link>
  <joint name="r_wrist_flex_joint" type="revolute">
    <parent link="r_forearm_link"/><child link="r_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0.0" effort="10" velocity="5.13"/>
  </joint>
  <link name="r_wrist_roll_link"/>
  <joint name="r_wrist_roll_joint" type="continuous">
    <parent link="r_wrist_flex_link"/><child link="r_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="r_gripper_palm_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/r_gripper_palm_link.stl"/></geometry></collision>
  </link>
  <joint name="r_gripper_palm_joint" type="fixed">
    <parent link="r_wrist_roll_link"/><child link="r_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_gripper_l_finger_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/r_gripper_l_finger_link.stl"/></geometry></collision>
  </link>
  <joint name="r_gripper_l_finger_joint" type="prismatic">
    <parent link="r_gripper_palm_link"/><child link="r_gripper_l_finger_link"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.045" effort="100" velocity="0.2"/>
  </joint>
  <link name="r_gripper_r_finger_link">
    <collision><geometry><mesh filename="package://regrip_pr2_twin_description/meshes/r_gripper_r_finger_link.stl"/></geometry></collision>
  </link>
  <joint name="r_gripper_r_finger_joint" type="prismatic">
    <parent link="r_gripper_palm_link"/><child link="r_gripper_r_finger_link"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.045" effort="100" velocity="0.2"/>
    <mimic joint="r_gripper_l_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <!-- between the fingertips -->
  <link name="r_gripper_tool_frame"/>
  <joint name="r_gripper_tool_joint" type="fixed">
    <parent link="r_gripper_palm_link"/><child link="r_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
</robot>
