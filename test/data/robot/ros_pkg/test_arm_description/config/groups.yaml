format: regrip-groups/1
robot: test_arm
arms:
  - name: arm
    base_link: base
    tip_link: tool
    home: [0.0, 0.3, -0.8, 0.0, 0.5, 0.0]
