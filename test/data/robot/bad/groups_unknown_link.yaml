format: regrip-groups/1
robot: test_arm
arms:
  - name: arm
    base_link: base
    tip_link: no_such_link
