# As ring_card.yaml, the twin's meshes checked as their triangles (FCL BVHs): the slow way a mesh
# robot was checked before hulls (docs/robot.md, "Mesh collision"; bench/mesh_collision.sh).
format: regrip-robot/1
robot: pr2_arms
urdf: urdf/pr2_arms.urdf
groups: config/groups.yaml
mesh_collision: mesh
base_pose: {p: [0.0, 0.55, -0.69], rpy: [0.0, 0.0, -1.5707963267948966]}
