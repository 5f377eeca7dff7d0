# The mesh twin of pr2_arms (docs/robot.md, "The mesh twin") in the ring-and-card puzzle, where
# data/puzzles/ring_card/robot.yaml puts the capsule robot: for `--robot` in tests and in
# bench/mesh_collision.sh. Its meshes checked as convex hulls (the default).
format: regrip-robot/1
robot: pr2_arms
urdf: urdf/pr2_arms.urdf
groups: config/groups.yaml
base_pose: {p: [0.0, 0.55, -0.69], rpy: [0.0, 0.0, -1.5707963267948966]}
