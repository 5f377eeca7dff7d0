# The second placement of the ring-and-card puzzle (docs/robot.md, "Placements";
# `regrip solve --robot data/puzzles/ring_card/robot_far.yaml`): the same robot as
# robot.yaml, facing the card from its front (+y) side, 0.2 m farther away.
#
# Why: in robot.yaml's placement one arm carries the ring through `change` alone and
# `flip` takes one or two grasps, so hand-offs are hardly exercised (the paper,
# Table I: 2, 7 and 13 switches). Here the shoulders are 0.8 m from the card and
# 0.25 m above its centre, 0.85 m from the ring, while an arm reaches about 1.0 m
# from its shoulder (0.1 + 0.4 + 0.321 m of links, 0.18 m of gripper): nearly
# stretched, an arm holds the ring only with its tool pointing roughly away from
# the shoulder, and the ring's turns on its way (a quarter turn about its axis to
# slide its gap along the card in `change`, half turns in `flip` and `dhook`) take
# every grasp out of that cone. No arm carries the ring from start to goal on any
# of change, flip, dhook (test/manipulation/ring_card_solve_test.cpp, "FarPlacement"),
# so every solution hands off; the three still solve (docs/benchmarks.md §7).
# Tried and rejected: the robot at the card's side (base at x = -0.55 or +0.55,
# facing it): the ring's axis then points at the robot and its turns are wrist
# rolls, one grasp carries `change` and `flip`. With the base at 0.80 or 0.85 m,
# `dhook` no longer solves (2-4 grasps per arm feasible at its start).
format: regrip-robot/1
robot: pr2_arms
# No urdf: the robot is found by name on the robot search path (docs/robot.md,
# "Finding the robot"), so a copy of this directory elsewhere still finds it.
# The root link 0.75 m in front of the card and 0.69 m below its centre, facing -y.
base_pose: {p: [0.0, 0.75, -0.69], rpy: [0.0, 0.0, -1.5707963267948966]}
