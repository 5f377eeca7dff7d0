# Problems of the ring-and-card puzzle (paper section IV-B, Fig. 5). Poses of the
# ring's frame (origin at its centre, axis along local z, gap around local +x) in
# the card's frame; q is [w, x, y, z].
#
# Hooked in a hole: the ring stands upright across the card (axis along x), its
# lowest point through the hole's centre, its gap pointing to the front (+y).
format: regrip-problems/1
problems:
  - name: change
    description: Unhook the ring from hole A and hook it into hole B.
    start: {p: [-0.05, 0.0, 0.095], q: [0.5, 0.5, 0.5, 0.5]}
    goal:  {p: [ 0.05, 0.0, 0.095], q: [0.5, 0.5, 0.5, 0.5]}
  - name: flip
    description: Take the ring out of hole A, turn it over, hook it back into hole A.
    start: {p: [-0.05, 0.0, 0.095], q: [0.5, 0.5, 0.5, 0.5]}
    # the start turned half a turn about the vertical: axis along -x, gap to the back
    goal:  {p: [-0.05, 0.0, 0.095], q: [0.5, 0.5, -0.5, -0.5]}
  - name: dhook
    description: >
      The ring lies flat through both holes; take it out, turn it over, hook it back
      through both holes.
    start: {p: [0.0, 0.0, 0.045], q: [0.70710678, 0.0, 0.0, 0.70710678]}
    # the start turned half a turn about the line through the holes (x)
    goal:  {p: [0.0, 0.0, 0.045], q: [0.0, 0.70710678, -0.70710678, 0.0]}
  - name: change_obstacle
    description: >
      change, with a block standing on the ridge (paper Fig. 5d): the ring can no
      longer pass over the ridge or slide straight from hole to hole.
    start: {p: [-0.05, 0.0, 0.095], q: [0.5, 0.5, 0.5, 0.5]}
    goal:  {p: [ 0.05, 0.0, 0.095], q: [0.5, 0.5, 0.5, 0.5]}
    obstacles:
      - name: block
        shape: {type: box, size: [0.06, 0.06, 0.15]}
        pose: {p: [0.0, 0.0, 0.175]}
