# The real PR2 as ROS ships it (data/robots/pr2, docs/robot.md "The real PR2"), where
# robot.yaml puts pr2_arms: its root link (base_footprint) 0.55 m in front of the card
# and 0.69 m below its centre, facing it; the torso held at 0.15 m (its groups file), so
# the shoulders are where pr2_arms' are. Use with --robot on any command.
format: regrip-robot/1
robot: pr2
urdf: ../../robots/pr2/pr2_description/urdf/robot.xml
groups: ../../robots/pr2/config/groups.yaml
# The PR2's fingertip pads are wider than pr2_arms': the side grasps sit 0.4 mm inward.
grasps: grasps_pr2.yaml
base_pose: {p: [0.0, 0.55, -0.69], rpy: [0.0, 0.0, -1.5707963267948966]}
