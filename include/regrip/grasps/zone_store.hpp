#pragma once
// Zones kept in a roadmap store (roadmap/store.hpp) and when they are stale
// (docs/robot.md, "Zones in the store"). Zones depend on the roadmap and on their
// inputs: the robot (URDF text, every mesh file it names, the groups file), where
// it stands (robot.yaml), the grasp set and the feasibility and zone parameters.
// The store records a hash of the inputs; a build recomputes
//   - every vertex when the inputs hash differs (or when asked to),
//   - else the vertices whose edges changed since their zones were computed,
//   - else nothing: the zones are up to date.
#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include "regrip/grasps/feasibility.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/grasps/zones.hpp"
#include "regrip/roadmap/graph.hpp"
#include "regrip/roadmap/store.hpp"

namespace regrip::grasps {

/// The store's metadata key of the zone inputs hash (named when it covered only
/// the grasp set; kept so existing stores read).
inline constexpr const char* kZoneInputsKey = "grasp_set_hash";

/// Hash (16 hex digits, core/hash.hpp) of everything zones are computed from
/// besides the roadmap: robot.yaml (which includes the robot's pose), the URDF
/// text, every mesh file the URDF names, the groups file, the grasp set, the
/// feasibility parameters and the zone seed (not the thread count or batch size:
/// results do not depend on them). A file that cannot be read hashes as missing.
std::string zoneInputsHash(const PuzzleRobot& robot, const FeasibilityParams& feasibility = {},
                           const ZoneParams& zones = {});

/// The zone inputs hash and its parts, so that a mismatch can say which input
/// differs (zone shards, zone_shards.hpp). Each is 16 hex digits.
struct ZoneInputs {
  std::string robot;      ///< robot.yaml, the URDF, its meshes, the groups file, the pose as loaded
  std::string grasp_set;  ///< GraspSet::hash()
  std::string params;     ///< the feasibility parameters and the zone seed
  std::string hash;       ///< zoneInputsHash(): all of the above, what the store records
};
ZoneInputs zoneInputs(const PuzzleRobot& robot, const FeasibilityParams& feasibility = {},
                      const ZoneParams& zones = {});

/// Which vertices a zones build computes.
struct ZoneBuildPlan {
  enum class Reason {
    kUpToDate,       ///< nothing to compute
    kAll,            ///< every vertex: asked for
    kInputsChanged,  ///< every vertex: no zones yet, or the inputs hash differs
    kEdgesChanged,   ///< the vertices whose edges changed
  };
  Reason reason = Reason::kUpToDate;
  std::vector<roadmap::VertexId> vertices;  ///< the vertices to compute (all of them for kAll, kInputsChanged)
  bool everyVertex() const { return reason == Reason::kAll || reason == Reason::kInputsChanged; }
};
const char* toString(ZoneBuildPlan::Reason r);

/// The staleness rule above, for a store whose graph has `vertex_count` vertices.
ZoneBuildPlan planZoneBuild(const roadmap::RoadmapStore& store, int vertex_count, const std::string& inputs_hash,
                            bool all);

struct [[nodiscard]] ZoneBuildResult {
  enum class Status { kUpToDate, kBuilt, kCancelled };
  Status status = Status::kUpToDate;
  ZoneBuildPlan plan;
  std::size_t vertices_done = 0;  ///< vertices computed (kCancelled: before the stop; nothing stored then)
  std::size_t records = 0;        ///< (vertex, arm, grasp) records stored
  std::size_t nonzero = 0;        ///< of them with a non-zero zone
};

/// Plans the build, computes the zones (computeZones: progress and cancellation
/// between batches) and stores them with the inputs hash in one transaction
/// (`params.shard` must be the whole build: a slice goes to a shard file,
/// buildZoneShard in zone_shards.hpp). When
/// cancelled nothing is stored and the store keeps its previous zones. When the
/// plan has no vertices but the graph is empty, the (empty) zones and the hash are
/// stored.
ZoneBuildResult buildZones(roadmap::RoadmapStore& store, const GraspChecker& checker, const roadmap::Graph& graph,
                           const std::string& inputs_hash, bool all, const ZoneParams& params = {},
                           const ZoneProgress& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace regrip::grasps
