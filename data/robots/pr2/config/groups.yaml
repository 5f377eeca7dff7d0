# Arm groups of the real PR2 (pr2_description/urdf/robot.xml; format in docs/robot.md).
# What the PR2's SRDF has no word for: the grippers, the arms' homes and the torso
# height. Each arm runs from torso_lift_link to the tool frame between the fingertips.
format: regrip-groups/1
robot: pr2
arms:
  - name: left
    base_link: torso_lift_link
    tip_link: l_gripper_tool_frame
    gripper:
      # The finger joint that moves the fingers (revolute; the other finger and both
      # fingertips mimic it). PR2's controller drives l_gripper_joint, the gap.
      joint: l_gripper_l_finger_joint
      # rad per metre of opening: each fingertip sits 0.09137 m out on its finger, so
      # opening ~ 2 * 0.09137 * sin(angle), 5.47 rad/m for small angles (0.5 % off at
      # the 30 mm pre-grasp opening).
      joint_per_opening: 5.472
      touch_links: [l_gripper_l_finger_tip_link, l_gripper_r_finger_tip_link]
    # shoulder pan, lift, upper-arm roll, elbow flex, forearm roll, wrist flex, wrist roll
    # [rad]: raised out to the side as pr2_arms', within the soft limits (shoulder
    # lift >= -0.3536, elbow <= -0.15, wrist flex <= -0.1).
    home: [1.5, -0.35, 0.0, -0.5, 0.0, -0.5, 0.0]
  - name: right
    base_link: torso_lift_link
    tip_link: r_gripper_tool_frame
    gripper:
      joint: r_gripper_l_finger_joint
      joint_per_opening: 5.472
      touch_links: [r_gripper_l_finger_tip_link, r_gripper_r_finger_tip_link]
    home: [-1.5, -0.35, 0.0, -0.5, 0.0, -0.5, 0.0]
# The torso lift at 0.15 m: the shoulders at pr2_arms' height (its torso is fixed there).
held_joints: {torso_lift_joint: 0.15}
