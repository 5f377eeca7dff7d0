format: regrip-problems/1
problems:
  - name: carry
    description: From the stand on the left to a point in the air on the right.
    start: {p: [0.55, 0.15, 0.80], q: [1, 0, 0, 0]}
    goal:  {p: [0.55, -0.15, 0.80], q: [1, 0, 0, 0]}
