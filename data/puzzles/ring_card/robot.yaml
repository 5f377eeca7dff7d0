# The robot of the ring-and-card puzzle (format in docs/robot.md): our PR2-class
# dual-arm robot, standing in front of the card (on the +y side, where the hooked
# ring's gap points), facing it. Poses are in the card's frame (x right, z up).
format: regrip-robot/1
robot: pr2_arms
# No urdf: the robot is found by name on the robot search path (docs/robot.md,
# "Finding the robot"), so a copy of this directory elsewhere still finds it.
# The root link (base_footprint, on the floor) 0.55 m in front of the card and 0.69 m
# below its centre, turned to face -y: the shoulders (0.94 m above the floor) are
# 0.6 m from the card and 0.25 m above its centre, both arms reach around it.
base_pose: {p: [0.0, 0.55, -0.69], rpy: [0.0, 0.0, -1.5707963267948966]}
