# Velocity and acceleration limits of pr2_arms in MoveIt's joint_limits.yaml format
# (docs/robot.md, "Joint limits"); they override the URDF's <limit velocity>. Found
# beside groups.yaml without being named in robot.yaml.
#
# Velocities: the roll joints are continuous and pr2_arms.urdf gives them no speed;
# 3.6 rad/s is the PR2's own description (pr2_description, <limit velocity="3.6"> on
# the forearm and wrist roll joints). Every other speed is the URDF's.
# Accelerations: no PR2 description states any; 2 rad/s^2 (2 m/s^2 for the fingers)
# is our conservative choice, not a measured value of the real robot.
joint_limits:
  l_forearm_roll_joint: {has_velocity_limits: true, max_velocity: 3.6, has_acceleration_limits: true, max_acceleration: 2.0}
  l_wrist_roll_joint: {has_velocity_limits: true, max_velocity: 3.6, has_acceleration_limits: true, max_acceleration: 2.0}
  r_forearm_roll_joint: {has_velocity_limits: true, max_velocity: 3.6, has_acceleration_limits: true, max_acceleration: 2.0}
  r_wrist_roll_joint: {has_velocity_limits: true, max_velocity: 3.6, has_acceleration_limits: true, max_acceleration: 2.0}
  l_shoulder_pan_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_shoulder_lift_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_upper_arm_roll_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_elbow_flex_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_wrist_flex_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_gripper_l_finger_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  l_gripper_r_finger_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_shoulder_pan_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_shoulder_lift_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_upper_arm_roll_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_elbow_flex_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_wrist_flex_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_gripper_l_finger_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
  r_gripper_r_finger_joint: {has_acceleration_limits: true, max_acceleration: 2.0}
