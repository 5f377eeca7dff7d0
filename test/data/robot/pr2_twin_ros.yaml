# The mesh twin of pr2_arms as a ROS package user brings it (test/app/ros_robot_cli_test.cpp;
# docs/robot.md, "The mesh twin"): every file named by package:// only, found through
# ROS_PACKAGE_PATH or --package-path by the package.xml name, which is not the folder's
# (test/data/robot/pr2_twin). Placed in the ring-and-card puzzle where robot.yaml puts
# the capsule robot; the SRDF is `regrip robot setup`'s.
format: regrip-robot/1
robot: pr2_arms
urdf: package://regrip_pr2_twin_description/urdf/pr2_arms.urdf
groups: package://regrip_pr2_twin_description/config/groups.yaml
srdf: package://regrip_pr2_twin_description/config/pr2_arms.srdf
base_pose: {p: [0.0, 0.55, -0.69], rpy: [0.0, 0.0, -1.5707963267948966]}
