#include "regrip/grasps/zones.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

#include "regrip/core/error.hpp"

namespace regrip::grasps {

ZoneShard ZoneShard::parse(const std::string& text, const std::string& field) {
  // Digits only on both sides: "1/3", not "+1/3", " 1/3" or "1/3x".
  const auto slash = text.find('/');
  auto number = [&](const std::string& s) -> long long {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoll(s);
  };
  const long long i = slash == std::string::npos ? -1 : number(text.substr(0, slash));
  const long long n = slash == std::string::npos ? -1 : number(text.substr(slash + 1));
  if (i < 0 || n < 0) throw InputError("", field, "'" + text + "' is not I/N (shard I of N, 1 <= I <= N, e.g. 2/3)");
  if (n < 1 || i < 1 || i > n)
    throw InputError("", field, "'" + text + "': shard I of N needs 1 <= I <= N (shards are numbered from 1)");
  return {int(i), int(n)};
}

void ZoneShard::validate() const { REGRIP_CHECK(count >= 1 && index >= 1 && index <= count, "shard 1 <= I <= N"); }

void ZoneParams::validate() const {
  REGRIP_CHECK(threads >= 0, "threads must be >= 0");
  REGRIP_CHECK(batch_vertices > 0, "batch_vertices must be positive");
  shard.validate();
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

std::vector<roadmap::ArmGrasp> zonePairs(const GraspChecker& checker) {
  std::vector<roadmap::ArmGrasp> pairs;
  for (int a = 0; a < int(checker.model().arms().size()); ++a)
    for (int g = 0; g < int(checker.grasps().grasps.size()); ++g)
      if (checker.graspForArm(a, g)) pairs.push_back({a, g});
  return pairs;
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
  const std::vector<roadmap::ArmGrasp> pairs = zonePairs(checker);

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
    // The batch's tasks of this shard (all of them for the whole build), in
    // (vertex, pair) order.
    std::vector<std::pair<roadmap::VertexId, const roadmap::ArmGrasp*>> tasks;
    tasks.reserve((b1 - b0) * per_vertex);
    for (std::size_t i = b0; i < b1; ++i)
      for (std::size_t p = 0; p < per_vertex; ++p)
        if (params.shard.contains(vertices[i], p)) tasks.push_back({vertices[i], &pairs[p]});
    std::vector<roadmap::ZoneRecord> batch(tasks.size());
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, batch.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
            GraspWorkspace& ws = workspaces.local();
            for (std::size_t t = r.begin(); t != r.end(); ++t) {
              const auto [v, p] = tasks[t];
              batch[t] = {
                  v, p->arm, p->grasp,
                  zoneValue(checker, ws, graph, v, p->arm, p->grasp, zoneSeed(params.seed, v, p->arm, p->grasp))};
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
