#include "regrip/grasps/zones.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "regrip/core/error.hpp"

namespace regrip::grasps {

void ZoneParams::validate() const {
  REGRIP_CHECK(threads >= 0, "threads must be >= 0");
  REGRIP_CHECK(batch_vertices > 0, "batch_vertices must be positive");
}

std::uint64_t zoneSeed(std::uint64_t base, roadmap::VertexId v, int arm, int grasp) {
  // splitmix64 over the task's coordinates: well mixed, independent of scheduling.
  std::uint64_t x = base ^ (std::uint64_t(std::uint32_t(v)) << 20) ^ (std::uint64_t(arm) << 56) ^ std::uint64_t(grasp);
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

double zoneValue(const GraspChecker& checker, GraspWorkspace& ws, const roadmap::Graph& graph, roadmap::VertexId v,
                 int arm, int grasp, std::uint64_t seed) {
  Rng rng(seed);
  const Configuration& x = graph.vertex(v);
  const PoseFeasibility at = checkAtPose(checker, ws, arm, grasp, x, rng);
  if (!at.feasible) return 0.0;
  // A vertex without edges offers no motion to use the grasp along: zone 0.
  auto edges = graph.neighbours(v);
  if (edges.empty()) return 0.0;
  // Shortest edges first: the running minimum then cuts the longer ones early
  // (each is followed only as far as the minimum so far, paper Fig. 3).
  std::sort(edges.begin(), edges.end(), [&](const auto& a, const auto& b) {
    const double la = graph.edge(a.second).length, lb = graph.edge(b.second).length;
    return la != lb ? la < lb : a.second < b.second;
  });
  double z = std::numeric_limits<double>::infinity();
  for (const auto& [nb, e] : edges) {
    const std::vector<Configuration> path{x, graph.vertex(nb)};
    const PathFeasibility f = followPath(checker, ws, arm, grasp, path, 0.0, at.q, rng, z);
    z = std::min(z, f.distance);
    if (z <= 0) break;
  }
  return z;
}

ZoneResult computeZones(const GraspChecker& checker, const roadmap::Graph& graph,
                        const std::vector<roadmap::VertexId>& vertices_in, const ZoneParams& params,
                        const ZoneProgress& progress, const std::atomic<bool>* cancel) {
  params.validate();
  std::vector<roadmap::VertexId> vertices = vertices_in;
  if (vertices.empty()) {
    vertices.resize(graph.vertexCount());
    std::iota(vertices.begin(), vertices.end(), 0);
  }
  struct Pair {
    int arm, grasp;
  };
  std::vector<Pair> pairs;
  for (int a = 0; a < int(checker.model().arms().size()); ++a)
    for (int g = 0; g < int(checker.grasps().grasps.size()); ++g)
      if (checker.graspForArm(a, g)) pairs.push_back({a, g});

  ZoneResult out;
  tbb::task_arena arena(params.threads > 0 ? params.threads : tbb::task_arena::automatic);
  tbb::enumerable_thread_specific<GraspWorkspace> workspaces([&] { return GraspWorkspace(checker); });
  const std::size_t per_vertex = pairs.size();
  for (std::size_t b0 = 0; b0 < vertices.size(); b0 += std::size_t(params.batch_vertices)) {
    if (cancel && cancel->load()) {
      out.cancelled = true;
      break;
    }
    const std::size_t b1 = std::min(vertices.size(), b0 + std::size_t(params.batch_vertices));
    std::vector<roadmap::ZoneRecord> batch((b1 - b0) * per_vertex);
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, batch.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
            GraspWorkspace& ws = workspaces.local();
            for (std::size_t t = r.begin(); t != r.end(); ++t) {
              const roadmap::VertexId v = vertices[b0 + t / per_vertex];
              const Pair& p = pairs[t % per_vertex];
              batch[t] = {v, p.arm, p.grasp,
                          zoneValue(checker, ws, graph, v, p.arm, p.grasp, zoneSeed(params.seed, v, p.arm, p.grasp))};
            }
          });
    });
    out.records.insert(out.records.end(), batch.begin(), batch.end());
    out.vertices_done = b1;
    if (progress) progress(b1, vertices.size());
  }
  return out;
}

}  // namespace regrip::grasps
