# A test puzzle for the plan layer (test/plan/): a 3 cm box on a wide stand in
# front of pr2_arms, far from anything the arms pass on straight joint motions.
# The robot's root is the world origin (robot.yaml), x forward, z up.
format: regrip-scene/1
name: plan_box
description: A 3 cm box on a stand in front of the robot, to be carried to the right.
robot: pr2_arms
metric_length: 0.03          # the box's half-diagonal is 0.026 m
motion_resolution: 0.001
workspace:
  min: [0.2, -0.5, 0.4]
  max: [1.0, 0.5, 1.3]
objects:
  - name: start_stand
    role: fixed
    # 8 x 8 cm, top at z = 0.784: 1 mm below the box at its start (centre z = 0.80).
    shape: {type: box, size: [0.08, 0.08, 0.30]}
    pose: {p: [0.55, 0.15, 0.634]}
  - name: box
    role: movable
    shape: {type: box, size: [0.03, 0.03, 0.03]}
