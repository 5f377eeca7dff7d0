# Acceleration limits of the real PR2's arm and finger joints in MoveIt's joint_limits.yaml
# format (docs/robot.md, "Joint limits"), found beside groups.yaml. Velocities stay the
# URDF's (every arm joint has <limit velocity>, the rolls 3.6 rad/s, the fingers 0.5 rad/s).
# Accelerations: the PR2's description states none; 2 rad/s^2 is our conservative choice,
# as for pr2_arms, not a measured value of the real robot.
joint_limits:
  l_shoulder_pan_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_shoulder_lift_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_upper_arm_roll_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_elbow_flex_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_forearm_roll_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_wrist_flex_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_wrist_roll_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_gripper_l_finger_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_gripper_r_finger_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_gripper_l_finger_tip_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_gripper_r_finger_tip_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_shoulder_pan_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_shoulder_lift_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_upper_arm_roll_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_elbow_flex_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_forearm_roll_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_wrist_flex_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_wrist_roll_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_gripper_l_finger_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_gripper_r_finger_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_gripper_l_finger_tip_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_gripper_r_finger_tip_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
