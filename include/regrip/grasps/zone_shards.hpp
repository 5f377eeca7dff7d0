#pragma once
// Zones across machines (docs/robot.md, "Zones across machines"): a zones build
// cut into N disjoint slices of its (vertex, arm, grasp) tasks (ZoneShard in
// zones.hpp), each computed anywhere into a shard file (roadmap/zone_shard_file.hpp,
// docs/formats.md "Zone shard"), then merged into the store in one transaction.
// Every task keeps its own seed (zoneSeed), so the merged store equals the one a
// single machine builds, record for record and bit for bit, with the same inputs
// hash. A shard carries the identity of what it was computed from -- the scene,
// the roadmap (zoneGraphHash), the robot, the grasp set, the parameters, the build
// plan -- and the merge refuses shards that do not belong together or to the
// store. No scheduler here: the shards are independent commands for whatever runs
// jobs (a Slurm array, GNU parallel).
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "regrip/grasps/feasibility.hpp"
#include "regrip/grasps/zone_store.hpp"
#include "regrip/grasps/zones.hpp"
#include "regrip/roadmap/graph.hpp"
#include "regrip/roadmap/store.hpp"

namespace regrip::grasps {

/// Hash (16 hex digits, core/hash.hpp) of a roadmap's vertices (their poses, bit
/// for bit) and edges (their end vertices), in id order: zones are a function of
/// them (the edge lengths follow from the poses and the metric, which the scene
/// hash covers).
std::string zoneGraphHash(const roadmap::Graph& graph);

struct [[nodiscard]] ZoneShardResult {
  enum class Status { kWritten, kCancelled };
  Status status = Status::kWritten;
  ZoneBuildPlan plan;             ///< the whole build's plan (the same for every shard)
  std::size_t vertices_done = 0;  ///< vertices of the plan whose batches are done
  std::size_t records = 0;        ///< (vertex, arm, grasp) records in the shard
  std::size_t tasks = 0;          ///< records of the whole build (every shard together)
  std::size_t nonzero = 0;        ///< of the shard's records with a non-zero zone
};

/// Plans the build as buildZones does (planZoneBuild with `inputs.hash`),
/// computes `params.shard`'s slice of its tasks (computeZones: progress and
/// cancellation between batches) and writes it to `out` with its identity, whole
/// or not at all. The store is only read. When cancelled nothing is written (an
/// `out` from before stays). A plan that is up to date writes a shard without
/// tasks: its merge changes nothing.
ZoneShardResult buildZoneShard(const roadmap::RoadmapStore& store, const GraspChecker& checker,
                               const roadmap::Graph& graph, const ZoneInputs& inputs, bool all,
                               const ZoneParams& params, const std::filesystem::path& out,
                               const ZoneProgress& progress = {}, const std::atomic<bool>* cancel = nullptr);

struct [[nodiscard]] ZoneMergeResult {
  enum class Status {
    kMerged,         ///< the zones of the shards' plan replaced in the store
    kNothingToMerge  ///< the shards' plan was up to date: the store is unchanged
  };
  Status status = Status::kNothingToMerge;
  ZoneBuildPlan::Reason reason = ZoneBuildPlan::Reason::kUpToDate;  ///< the shards' plan
  int shards = 0;                                                   ///< N
  std::size_t vertices = 0;                                         ///< vertices of the plan
  std::size_t records = 0;                                          ///< records stored
  std::size_t nonzero = 0;                                          ///< of them with a non-zero zone
  std::string inputs_hash;                                          ///< recorded in the store
};

/// Puts all N shards of one build into `store`, in one transaction: the zones of
/// the plan's vertices (every vertex for an "all" or "inputs changed" plan) are
/// replaced by the shards' records and the inputs hash is recorded, exactly as
/// buildZones stores a one-machine build. Nothing is stored unless every check
/// passes, so a refused merge leaves the store as it was.
/// @throws InputError naming a shard file and the field when a file is not a zone
/// shard; when two shards differ in `shard_count`, `scene_hash`, `graph_hash`,
/// `robot_hash`, `grasp_set_hash`, `params_hash`, `inputs_hash`, `plan`,
/// `vertices` or `pairs` (shards of another build); when the shards' scene or
/// roadmap is not the store's (`scene_hash`, `graph_hash`: the roadmap grew since);
/// when a shard is given twice or shards overlap (`shard_index`, `zones`), when a
/// shard holds a record outside its slice or misses one of it (`zones`); when
/// shards of the N are missing (`shard_count`, naming them: a merge of fewer than
/// N is refused, never partial); for a plan of the vertices whose edges changed,
/// when the store's zones changed since the shards were planned (`plan`).
ZoneMergeResult mergeZoneShards(roadmap::RoadmapStore& store, const std::vector<std::filesystem::path>& shards);

}  // namespace regrip::grasps
