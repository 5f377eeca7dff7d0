#pragma once
// The convex hull of a point set, through qhull (Debian's libqhull-r). A robot link's mesh
// replaced by its hull is checked as an FCL convex shape (GJK on a support function), which
// costs a small fraction of a triangle-BVH check (docs/robot.md, "Mesh collision").
#include <optional>
#include <string>
#include <vector>

#include "regrip/geometry/mesh.hpp"

namespace regrip::geometry {

struct [[nodiscard]] ConvexHullResult {
  enum class Status {
    kOk,
    kDegenerate,  ///< fewer than 4 points, or all of them (nearly) in one plane: no volume
  };
  Status status = Status::kOk;
  /// The hull's vertices (a subset of the input points) and its faces, triangulated, counter-
  /// clockwise seen from outside: a closed convex polyhedron. Empty unless kOk.
  Mesh hull;
  std::string message;  ///< qhull's words when it refused the input
  bool ok() const { return status == Status::kOk; }
};

/// The convex hull of `points` (qhull options "Qt": triangulated output; coplanar points are
/// dropped from the vertices, so a tessellated box face gives 2 triangles, not its grid).
/// Thread-safe (qhull's reentrant library, one context per call).
ConvexHullResult convexHull(const std::vector<Eigen::Vector3d>& points);

}  // namespace regrip::geometry
