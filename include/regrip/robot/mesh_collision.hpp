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
#include <utility>
#include <vector>

#include "regrip/geometry/mesh.hpp"

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace regrip::robot {

/// How mesh collision elements are checked (LoadOptions, robot.yaml `mesh_collision`).
enum class MeshCollision {
  /// Per mesh: its hull where the hull deviates from it by at most
  /// kAutoHullDeviation, else its triangles. The default: the answers stay the mesh's
  /// (within that deviation) and every near-convex link gets the fast test.
  kAuto,
  kHull,  ///< the mesh's convex hull (fcl::Convex) for every mesh: conservative, fast
  kMesh,  ///< the mesh's triangles (fcl::BVHModel<OBBRSS>): a surface test, as given
};

/// kAuto's bound on a hull's deviation [m]: 2 mm, about the ring's clearance in the card's
/// holes (1.5-2 mm a side), so a hull never closes a gap the puzzle relies on. Our mesh
/// twin's hulls are all within it (0.38 mm); of the real PR2's 37 meshes only the wrist
/// flex links' are (0.14 mm): its base (245 mm), torso, shoulders, upper arms and forearms
/// (19-145 mm), fingers (9 mm), palms (5.7 mm) and wrist rolls (3.8 mm) keep their triangles.
constexpr double kAutoHullDeviation = 0.002;

/// "auto", "hull" or "mesh".
const char* toString(MeshCollision mode);
/// The mode named `name` ("auto", "hull", "mesh"), or nothing.
std::optional<MeshCollision> parseMeshCollision(const std::string& name);

struct MeshCollisionGeometry {
  std::shared_ptr<const fcl::CollisionGeometry<double>> fcl;
  /// The hull checked in place of the mesh; null when the mesh is checked as it is (kMesh,
  /// kAuto with a hull too far off, or a flat mesh that has no hull with volume).
  std::shared_ptr<const geometry::Mesh> hull;
  /// hullDeviation(mesh, hull) [m] of the hull used, or under kAuto of the one refused; 0
  /// when no hull was computed.
  double hull_deviation = 0;
  /// When `fcl` is the triangles: the mesh's hull as a solid that contains them (null for a
  /// flat mesh). A body clear of it is clear of the mesh, and its distance is a lower bound
  /// of the mesh's: the checks test it first and descend to the triangles only where it
  /// does not decide (docs/robot.md, "Mesh collision"), so the answers stay the mesh's.
  std::shared_ptr<const fcl::CollisionGeometry<double>> bound;
  /// Why a hull was asked for and not used (qhull's reason), else empty.
  std::string note;
};

/// The collision geometry of a mesh in `mode`. kHull and kAuto fall back to the BVH (with a
/// note) when the mesh is flat: a plane has no hull with volume, and the BVH of a flat mesh
/// is cheap. kAuto keeps the BVH when the hull deviates more than `max_deviation`.
MeshCollisionGeometry meshCollisionGeometry(const geometry::Mesh& mesh, MeshCollision mode,
                                            double max_deviation = kAutoHullDeviation);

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
  MeshCollision mode = MeshCollision::kAuto;
  int meshes = 0;                 ///< <collision><mesh> elements
  int hulls = 0;                  ///< of them checked as hulls
  std::size_t triangles = 0;      ///< in the meshes
  std::size_t hull_vertices = 0;  ///< in the hulls
  double max_deviation = 0;       ///< the largest deviation of a hull used [m]
  std::string max_deviation_link;
  /// The links whose meshes are checked as triangles because their hulls deviate too far
  /// (kAuto), worst first, with those deviations [m].
  std::vector<std::pair<std::string, double>> as_triangles;
  /// One line: "mesh collision (auto): 37 meshes (30260 triangles), 31 as hulls (5,210
  /// vertices), largest hull deviation 1.71 mm (link l_gripper_palm_link); as triangles, their
  /// hulls off by more than 2 mm: base_link 245.36 mm, torso_lift_link 60.1 mm, ..."; empty
  /// without meshes.
  std::string str() const;
};
MeshCollisionSummary summarizeMeshCollision(const RobotModel& model);

}  // namespace regrip::robot
