#pragma once
// How a robot link's <collision><mesh> becomes FCL geometry (docs/robot.md, "Mesh collision").
// A triangle BVH is an exact surface test but slow: each check descends two bounding-volume
// trees and tests triangle pairs. The mesh's convex hull, as an fcl::Convex, is one GJK query
// on a support function (FCL walks the hull's vertex graph), an order of magnitude faster; it
// contains the mesh, so it never misses a collision the mesh would find, and may report one
// where the hull's surface stands off the mesh: by at most `hull_deviation`.
#include <memory>
#include <optional>
#include <string>

#include "regrip/geometry/mesh.hpp"

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace regrip::robot {

/// How mesh collision elements are checked (LoadOptions, robot.yaml `mesh_collision`).
enum class MeshCollision {
  kHull,  ///< the mesh's convex hull (fcl::Convex): conservative, fast. The default.
  kMesh,  ///< the mesh's triangles (fcl::BVHModel<OBBRSS>): a surface test, as given
};

/// "hull" or "mesh".
const char* toString(MeshCollision mode);
/// The mode named `name` ("hull", "mesh"), or nothing.
std::optional<MeshCollision> parseMeshCollision(const std::string& name);

struct MeshCollisionGeometry {
  std::shared_ptr<const fcl::CollisionGeometry<double>> fcl;
  /// The hull checked in place of the mesh; null when the mesh is checked as it is (kMesh, or
  /// a flat mesh that has no hull with volume).
  std::shared_ptr<const geometry::Mesh> hull;
  /// hullDeviation(mesh, *hull) [m]; 0 without a hull.
  double hull_deviation = 0;
  /// Why a hull was asked for and not used (qhull's reason), else empty.
  std::string note;
};

/// The collision geometry of a mesh in `mode`. kHull falls back to the BVH (with a note) when
/// the mesh is flat: a plane has no hull with volume, and the BVH of a flat mesh is cheap.
MeshCollisionGeometry meshCollisionGeometry(const geometry::Mesh& mesh, MeshCollision mode);

/// How far the hull's surface may be from the mesh's [m]: the largest distance from a point of
/// the hull's surface to the mesh's surface, over the hull's vertices, edge midpoints and face
/// centroids (FCL distance queries on the mesh's BVH). 0 up to rounding when the mesh is convex
/// (every hull face lies on mesh faces); for a U-shaped mesh, about half the gap between its
/// prongs (the middle of the hull's lid). A sampled value: between the samples it can be larger
/// by up to half a hull edge's length times the face's tilt to the mesh.
double hullDeviation(const geometry::Mesh& mesh, const geometry::Mesh& hull);

class RobotModel;

/// What a loaded robot's mesh collision elements became, for the commands to report.
struct MeshCollisionSummary {
  int meshes = 0;                 ///< <collision><mesh> elements
  int hulls = 0;                  ///< of them checked as hulls
  std::size_t triangles = 0;      ///< in the meshes
  std::size_t hull_vertices = 0;  ///< in the hulls
  double max_deviation = 0;       ///< the largest hull deviation [m]
  std::string max_deviation_link;
  /// One line: "mesh collision: 21 meshes (30,096 triangles), 21 as hulls (10,612 vertices),
  /// largest hull deviation 0.00 mm (link base_link)"; empty without meshes.
  std::string str() const;
};
MeshCollisionSummary summarizeMeshCollision(const RobotModel& model);

}  // namespace regrip::robot
