# The ring-and-card puzzle (paper section IV-A, Figs. 1 and 5), in the card's frame:
# the card stands in the x-z plane (x to the right, z up), its faces normal to y,
# centred at the origin. Every shape is generated from the parameters below.
format: regrip-scene/1
name: ring_card
description: >
  A thin ring with a small missing arc, hooked through a card with two holes. The
  ring leaves a hole only by sliding the card's material through its gap, with
  1.5 to 2.0 mm of clearance a side. A thick ridge on the card's top edge, between
  the holes, stops the ring from being turned over just above the card.
robot: pr2_arms

# L of the metric d = |dp| + L * angle: the ring's major radius. Every point of the
# ring lies within L + tube radius of its origin.
metric_length: 0.05
# Motion checks step at most this far under the metric (so no point of the ring
# moves more than about 0.5 mm between checks): a third of the gap clearance.
motion_resolution: 0.0005
# Bounds on the ring's centre.
workspace:
  min: [-0.30, -0.25, -0.10]
  max: [ 0.30,  0.25,  0.25]

objects:
  - name: card
    role: fixed
    shape:
      type: plate_with_holes
      size: [0.20, 0.14, 0.003]          # width (x), height (z), thickness (y)
      holes:
        - {center: [-0.05, 0.045], radius: 0.012}   # hole A
        - {center: [ 0.05, 0.045], radius: 0.012}   # hole B
      segments_per_side: 8
  - name: ridge
    role: fixed
    shape: {type: box, size: [0.05, 0.012, 0.03]}
    pose: {p: [0.0, 0.0, 0.085]}         # on the top edge (z = 0.07), between the holes
  - name: stand
    role: fixed
    shape: {type: box, size: [0.06, 0.04, 0.10]}
    pose: {p: [0.0, 0.0, -0.12]}         # below the card's bottom edge (z = -0.07)
  - name: ring
    role: movable
    shape:
      type: torus_arc
      major_radius: 0.05
      minor_radius: 0.004
      gap_width: 0.006                   # at the inner edge: card 0.003 + 2 x 1.5 mm
      ring_segments: 96
      tube_segments: 16
