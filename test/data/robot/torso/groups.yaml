# torso_arms.urdf with its torso lift held at 0.15 m: the arms start on the torso,
# above the held joint (docs/robot.md, "Held joints").
format: regrip-groups/1
robot: torso_arms
held_joints: {torso_lift_joint: 0.15}
arms:
  - name: left
    base_link: torso_link
    tip_link: l_tool
    home: [0.5, 0.3]
  - name: right
    base_link: torso_link
    tip_link: r_tool
    home: [-0.5, -0.3]
