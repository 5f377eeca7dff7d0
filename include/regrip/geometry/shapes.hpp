#pragma once
// Procedural shapes of the bundled puzzles: the ring and card (paper section IV-A,
// Figs. 1, 5) and the twisted bar (docs/puzzle.md, "The twisted-bar puzzle").
#include <vector>

#include "regrip/geometry/mesh.hpp"

namespace regrip::geometry {

/// An axis-aligned box centred at the origin, sides `size` [m].
Mesh boxMesh(const Eigen::Vector3d& size);

struct TorusArcParams {
  double major_radius = 0.05;   ///< centre of the tube to the ring's axis [m]
  double minor_radius = 0.004;  ///< tube radius [m]
  /// Missing arc, as an angle [rad], centred on the local +x axis. The end faces
  /// are planes through the ring's axis (local z).
  double gap_angle = 0.13;
  int ring_segments = 96;  ///< segments along the present arc
  int tube_segments = 16;  ///< segments around the tube
};

/// A torus in the local x-y plane (axis local z) with a missing arc around +x,
/// closed by flat end caps: watertight.
Mesh torusArc(const TorusArcParams& params);

/// The gap angle whose end faces are `gap_width` apart at the ring's inner edge
/// (radius major - minor): the narrowest part of the gap.
double gapAngleForWidth(double major_radius, double minor_radius, double gap_width);

struct Hole {
  Eigen::Vector2d center;  ///< (x, z) in the plate's plane [m]
  double radius;           ///< [m]
};

struct PlateParams {
  double width = 0.20;       ///< along x [m]
  double height = 0.14;      ///< along z [m]
  double thickness = 0.003;  ///< along y [m]
  std::vector<Hole> holes;
  int hole_segments_per_side = 8;  ///< the hole rim has 4x this many vertices
};

/// A plate in the x-z plane, centred at the origin, thickness along y, with
/// circular through-holes. Triangulated on a tensor grid so that faces, outer
/// walls and hole walls share vertices: watertight, no T-junctions.
/// @throws InputError when a hole leaves the plate or two holes overlap.
Mesh plateWithHoles(const PlateParams& params);

struct TwistedBarParams {
  double length = 0.2;      ///< along the local x axis, centred at the origin [m]
  double width = 0.05;      ///< side of the cross-section along local y at x = 0 [m]
  double thickness = 0.01;  ///< side of the cross-section along local z at x = 0 [m]
  /// Total turn of the cross-section about +x from the -x end to the +x end [rad]
  /// (right-handed; negative turns the other way). The section at x is turned by
  /// twist * x / length, so the ends are at -twist/2 and +twist/2.
  double twist = 1.5707963267948966;
  int segments = 96;           ///< slabs along the length (even, so the diagonals alternate evenly)
  int width_segments = 8;      ///< vertices per width side of the section, less one
  int thickness_segments = 2;  ///< vertices per thickness side of the section, less one
};

/// A rectangular bar twisted about its axis (local x): a thickened helicoidal strip,
/// the moving piece of the twisted-bar puzzle (after OMPL.app's Twistycool). Sections
/// at `segments` + 1 stations, each the width x thickness rectangle turned about x,
/// joined by quads whose diagonals alternate from slab to slab (so the triangulation
/// leans neither way on average), capped by fans at the ends: watertight, outward.
/// Its volume is exactly length * width * thickness * (1 + 2 cos^2(d)) / 3 with
/// d = twist / (2 segments) (the prismatoid formula per slab); the smooth bar's is
/// length * width * thickness, as a twist keeps every section's area.
/// @throws InputError when a size is not positive or a segment count too small.
Mesh twistedBar(const TwistedBarParams& params);

}  // namespace regrip::geometry
