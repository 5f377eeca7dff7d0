#pragma once
// Triangle meshes: the geometry the collision checker, the exporters and the
// viewer all share, so what you see is what is checked.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "regrip/core/configuration.hpp"

namespace regrip::geometry {

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;      ///< in the shape's own frame [m]
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside

  std::size_t triangleCount() const { return triangles.size(); }
  /// Axis-aligned bounds of the vertices.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds() const;
  /// Signed volume (positive for a closed, outward-oriented mesh).
  double volume() const;
  /// True when every undirected edge is shared by exactly two triangles, in
  /// opposite directions (a closed, consistently oriented 2-manifold).
  bool isWatertight() const;
  /// Appends `other`, transformed by X.
  void append(const Mesh& other, const Configuration& X = Configuration::identity());
  Mesh transformed(const Configuration& X) const;
};

/// A shape of the scene: a box primitive (checked as an FCL box, exact and fast)
/// or a triangle mesh. `mesh` is always filled (for a box, its 12 triangles), so
/// exporters and the viewer need no special case.
struct Shape {
  enum class Kind { kBox, kMesh };
  Kind kind = Kind::kMesh;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< full side lengths, for kBox
  std::shared_ptr<const Mesh> mesh;

  static Shape box(const Eigen::Vector3d& size);
  static Shape fromMesh(Mesh mesh);
};

}  // namespace regrip::geometry
