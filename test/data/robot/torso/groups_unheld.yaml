# As groups.yaml without held_joints: torso_lift_joint moves the arms' base.
format: regrip-groups/1
robot: torso_arms
arms:
  - name: left
    base_link: torso_link
    tip_link: l_tool
