format: regrip-groups/1
robot: test_arm
arms:
  - name: arm
    base_link: base
    tip_link: tool
    tip_lnk: tool
