format: regrip-robot/1
robot: pr2_arms
base_pose: {p: [0.0, 0.0, 0.0]}
