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
#include <vector>

#include "regrip/grasps/feasibility.hpp"
#include "regrip/roadmap/graph.hpp"
#include "regrip/roadmap/store.hpp"

namespace regrip::grasps {

struct ZoneParams {
  int threads = 0;         ///< worker threads; 0: all cores
  int batch_vertices = 8;  ///< vertices per batch (progress and cancellation granularity)
  std::uint64_t seed = 1;  ///< base seed of the per-task generators
  /// @throws std::logic_error on a negative thread count or a non-positive batch.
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

/// Zones of `vertices` (every vertex when empty) for every arm and its grasps.
/// `cancel`, when given, is polled between batches.
ZoneResult computeZones(const GraspChecker& checker, const roadmap::Graph& graph,
                        const std::vector<roadmap::VertexId>& vertices, const ZoneParams& params = {},
                        const ZoneProgress& progress = {}, const std::atomic<bool>* cancel = nullptr);

}  // namespace regrip::grasps
