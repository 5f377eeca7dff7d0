#pragma once
// Procedural shapes of the ring-and-card puzzle (paper section IV-A, Figs. 1, 5).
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

}  // namespace regrip::geometry
