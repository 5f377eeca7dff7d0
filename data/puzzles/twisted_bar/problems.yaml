# Problems of the twisted-bar puzzle: poses of the bar's frame (origin at its centre,
# axis along local x, the middle section's width along local y) in the wall's frame;
# the wall fills |x| <= 0.005. Every start and goal is 0.2 from the wall, where the
# bar turns freely.
format: regrip-problems/1
problems:
  - name: through
    description: From in front of the wall, the bar across the window's axis (along y), to behind it, upright (along z).
    start: {p: [-0.2, 0.0, 0.0], rpy: [0.0, 0.0, 1.5707963267948966]}
    goal:  {p: [ 0.2, 0.0, 0.0], rpy: [0.0, 1.5707963267948966, 0.0]}
  - name: back
    description: >
      From behind the wall back to the front, the bar starting end-for-end along the
      window's axis, rolled 45 degrees and off the axis, to a tilted goal.
    start: {p: [ 0.2, 0.03, -0.02], rpy: [0.7853981633974483, 0.0, 3.141592653589793]}
    goal:  {p: [-0.2, -0.02, 0.03], rpy: [0.0, 0.7, -0.9]}
