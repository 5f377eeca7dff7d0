#pragma once
// Triangle meshes of the URDF primitives (box, sphere, cylinder) at a chosen density, as a CAD
// exporter writes them: curved surfaces within a chord tolerance, flat faces subdivided to a
// maximum edge length. They make mesh robots out of primitive ones (robot/mesh_export.hpp), so
// mesh collision can be measured against the exact primitives (docs/robot.md, "Mesh collision").
#include "regrip/geometry/mesh.hpp"

namespace regrip::geometry {

/// Where the tessellated surface lies relative to the exact one.
enum class Fit {
  /// Every vertex on the exact surface: the mesh lies inside the solid (it can miss contacts
  /// by up to the chord tolerance).
  kInscribed,
  /// Every face plane at or beyond the exact surface: the mesh contains the solid (it never
  /// misses a contact; it may report one up to its `outward deviation` early).
  kCircumscribed,
};

struct TessellationParams {
  /// Largest distance between a curved surface and the chords replacing it [m]. A sphere's
  /// triangles span a chord each way, so their planes sag by up to about twice this: the
  /// inscribed fit's faces, and the circumscribed fit's vertices stand out, by up to ~2x.
  double chord_tolerance = 2e-4;
  /// Flat faces (box sides, cylinder caps, the cylinder's side along its axis) are split so
  /// that no edge is longer than this [m].
  double max_edge = 0.03;
  Fit fit = Fit::kCircumscribed;
  /// Fewest segments around a circle, whatever the tolerance.
  int min_segments = 8;
  /// @throws std::logic_error when a value is not positive.
  void validate() const;
};

/// Segments around a circle of radius r so that a chord deviates at most `chord_tolerance`
/// from the arc: the smallest n with r (1 - cos(pi / n)) <= tol, at least `min_segments`.
int segmentsForTolerance(double radius, const TessellationParams& params);

/// A box centred at the origin, sides `size` [m], each face a grid of squares-ish quads:
/// watertight, exact (a box has no curvature, `fit` does not apply).
Mesh tessellatedBox(const Eigen::Vector3d& size, const TessellationParams& params = {});

/// A UV sphere of radius r at the origin, poles on z: `rings` latitude bands of `segments`
/// quads (triangles at the poles), every vertex on the sphere (inscribed), watertight.
Mesh uvSphere(double radius, int rings, int segments);

/// A UV sphere of radius r at the origin (poles on z), watertight, its segments from the chord
/// tolerance and half as many latitude bands. Circumscribed: the vertices
/// are scaled out until every triangle's plane is at distance >= r from the centre.
Mesh tessellatedSphere(double radius, const TessellationParams& params = {});

/// A cylinder of radius r and length l along z, centred at the origin, watertight; the side is
/// split along z and the caps into rings. Circumscribed: the vertices at radius r / cos(pi / n),
/// so every side face is tangent to the exact cylinder.
Mesh tessellatedCylinder(double radius, double length, const TessellationParams& params = {});

}  // namespace regrip::geometry
