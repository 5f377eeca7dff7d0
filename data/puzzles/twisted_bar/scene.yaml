# The twisted-bar puzzle (docs/puzzle.md, "The twisted-bar puzzle"), after OMPL.app's
# Twistycool: a bar whose section turns a quarter turn along its length passes a
# fixed wall's narrow window only by screwing through it. An object-level puzzle: no
# robot, no operator queries, no grasps. In the wall's frame: the wall fills
# |x| <= 0.005, the window is centred on the x axis, 0.112 wide (y) by 0.045 high (z).
format: regrip-scene/1
name: twisted_bar
description: >
  A 0.2 m bar, its 80 x 10 mm section twisted by 90 degrees from end to end, passes a
  10 mm wall through a 112 x 45 mm window. A section turned by 45 degrees is 64 mm
  high, so no straight pass fits: the bar must turn about its axis at the twist rate
  (a quarter turn per bar length) while it moves through, with about 16 mm of
  clearance a side.

# L of the metric d = |dp| + L * angle: the bar's half length. Every point of the bar
# lies within 1.08 L of its origin.
metric_length: 0.1
# Motion checks step at most this far under the metric (no point of the bar moves
# more than about 5 mm between checks): a third of the window's clearance.
motion_resolution: 0.005
# Bounds on the bar's centre. The wall reaches 0.3 from the window's axis, beyond
# these bounds plus the bar's reach (0.06 + 0.108): the bar cannot pass around it.
workspace:
  min: [-0.25, -0.06, -0.06]
  max: [ 0.25,  0.06,  0.06]

objects:
  # The wall, 0.6 x 0.6 m and 10 mm thick, as four boxes around the window.
  - name: wall_left
    role: fixed
    shape: {type: box, size: [0.01, 0.244, 0.6]}     # y from -0.3 to -0.056
    pose: {p: [0.0, -0.178, 0.0]}
  - name: wall_right
    role: fixed
    shape: {type: box, size: [0.01, 0.244, 0.6]}     # y from 0.056 to 0.3
    pose: {p: [0.0, 0.178, 0.0]}
  - name: wall_top
    role: fixed
    shape: {type: box, size: [0.01, 0.112, 0.2775]}  # z from 0.0225 to 0.3
    pose: {p: [0.0, 0.0, 0.16125]}
  - name: wall_bottom
    role: fixed
    shape: {type: box, size: [0.01, 0.112, 0.2775]}  # z from -0.3 to -0.0225
    pose: {p: [0.0, 0.0, -0.16125]}
  - name: bar
    role: movable
    # Along local x; the section's width along y at x = 0, turned about x by
    # twist * x / length (-45 degrees at the -x end, +45 at the +x end).
    shape: {type: twisted_bar, length: 0.2, width: 0.08, thickness: 0.01, twist: 1.5707963267948966,
            segments: 48, width_segments: 8, thickness_segments: 2}
