# Arm groups of pr2_arms.urdf (format in docs/robot.md). Each arm is the chain from
# base_link to tip_link (the tool frame between the fingertips), its parallel-jaw
# gripper, and a home configuration where the arm waits while the other one works.
format: regrip-groups/1
robot: pr2_arms
# The twin's torso lift is prismatic (urdf/pr2_arms.urdf): held where pr2_arms fixes it.
held_joints: {torso_lift_joint: 0.15}
arms:
  - name: left
    base_link: torso_lift_link
    tip_link: l_gripper_tool_frame
    gripper:
      joint: l_gripper_l_finger_joint     # the right finger mimics it
      joint_per_opening: 0.5              # each finger moves half the opening
      touch_links: [l_gripper_l_finger_link, l_gripper_r_finger_link]
    # shoulder pan, lift, upper-arm roll, elbow flex, forearm roll, wrist flex, wrist roll
    # [rad]: the arm raised out to the side, clear of the workspace in front.
    home: [1.5, -0.4, 0.0, -0.5, 0.0, -0.5, 0.0]
  - name: right
    base_link: torso_lift_link
    tip_link: r_gripper_tool_frame
    gripper:
      joint: r_gripper_l_finger_joint
      joint_per_opening: 0.5
      touch_links: [r_gripper_l_finger_link, r_gripper_r_finger_link]
    home: [-1.5, -0.4, 0.0, -0.5, 0.0, -0.5, 0.0]
# Pairs never checked besides the derived ones (rigid, adjacent, always colliding):
allowed_collisions:
  - links: [l_gripper_l_finger_link, l_gripper_r_finger_link]
    reason: fingers of one gripper close on each other by design
  - links: [r_gripper_l_finger_link, r_gripper_r_finger_link]
    reason: fingers of one gripper close on each other by design
