# Held joints only: the arms come from the SRDF (torso_arms.srdf).
format: regrip-groups/1
robot: torso_arms
held_joints: {torso_lift_joint: 0.15}
