#pragma once
// Grasp zones (paper section III-B, Fig. 3): for a roadmap vertex x, an arm and
// one of its grasps g, z(x, g) is the minimum over the edges leaving x of how far
// g can be used while moving the object along the edge from x; 0 where g is
// infeasible at x. Computed offline on all cores (oneTBB), in batches of vertices
// between which progress is reported and cancellation is honoured.
//
// Determinism: every (vertex, arm, grasp) task draws from its own Rng seeded by
// zoneSeed(), so the result does not depend on the thread count or schedule.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "regrip/grasps/feasibility.hpp"
#include "regrip/roadmap/graph.hpp"
#include "regrip/roadmap/store.hpp"
#include "regrip/roadmap/zone_shard_file.hpp"

namespace regrip::grasps {

/// One of `count` disjoint slices of a zones build's (vertex, arm, grasp) tasks,
/// for building zones on several machines (docs/robot.md, "Zones across
/// machines"). Task (v, p) -- vertex id v, the p-th (arm, grasp) pair of the
/// build in arm-major order -- belongs to slice ((v + p) mod count) + 1: each
/// vertex's pairs are dealt across the slices, and each pair across the vertices,
/// so neither a costly vertex nor a costly grasp lands on one machine; each slice
/// gets floor(P/count) or ceil(P/count) of a vertex's P pairs. A function of the
/// ids alone: every machine computes the same slices.
struct ZoneShard {
  int index = 1;  ///< 1-based: 1 <= index <= count
  int count = 1;  ///< the number of slices; 1: the whole build
  bool whole() const { return count == 1; }
  bool contains(roadmap::VertexId v, std::size_t pair) const {
    return (std::size_t(v) + pair) % std::size_t(count) == std::size_t(index - 1);
  }
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
  /// "I/N" with 1 <= I <= N.
  /// @throws InputError naming `field` otherwise.
  static ZoneShard parse(const std::string& text, const std::string& field);
  /// @throws std::logic_error unless 1 <= index <= count.
  void validate() const;
};

struct ZoneParams {
  int threads = 0;         ///< worker threads; 0: all cores
  int batch_vertices = 8;  ///< vertices per batch (progress and cancellation granularity)
  std::uint64_t seed = 1;  ///< base seed of the per-task generators
  ZoneShard shard;         ///< which slice of the tasks to compute (default: all of them)
  /// @throws std::logic_error on a negative thread count, a non-positive batch or a bad shard.
  void validate() const;
};

/// Called from the calling thread after each batch: vertices done, vertices in all.
using ZoneProgress = std::function<void(std::size_t done, std::size_t total)>;

struct [[nodiscard]] ZoneResult {
  std::vector<roadmap::ZoneRecord> records;  ///< every (vertex, arm, grasp-for-arm), zeros included
  bool cancelled = false;                    ///< stopped between batches; records then hold finished batches only
  std::size_t vertices_done = 0;
};

std::uint64_t zoneSeed(std::uint64_t base, roadmap::VertexId v, int arm, int grasp);

/// z(x, g) of one vertex, arm and grasp (the unit of work of computeZones).
double zoneValue(const GraspChecker& checker, GraspWorkspace& ws, const roadmap::Graph& graph, roadmap::VertexId v,
                 int arm, int grasp, std::uint64_t seed);

/// The (arm, grasp) pairs of a zones build in task order: every arm, and the
/// grasps of the set that arm may use (GraspChecker::graspForArm), arm-major.
std::vector<roadmap::ArmGrasp> zonePairs(const GraspChecker& checker);

/// Zones of `vertices` (every vertex when empty) for every arm and its grasps, or
/// of `params.shard`'s slice of those tasks. `cancel`, when given, is polled
/// between batches; progress counts the vertices of the batches done.
ZoneResult computeZones(const GraspChecker& checker, const roadmap::Graph& graph,
                        const std::vector<roadmap::VertexId>& vertices, const ZoneParams& params = {},
                        const ZoneProgress& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace regrip::grasps
