#pragma once
// Growing a roadmap from a set of queries (paper section III-A): the operator's
// keyframe chains (Algorithm 1 on each consecutive pair of keyframes), then
// random queries between sampled valid configurations. The one copy of this loop:
// `regrip roadmap build`, `regrip bench object`, the kernels benchmark and the
// tests all call growRoadmap.
//
// Seeding: RunPlanner (roadmap/grow.hpp) and the samplers draw from OMPL's
// process-wide generator, and nothing else here is random. Seed it once with
// roadmap::seedOmpl before growing (the CLI's --seed); the same seed, queries and
// parameters then grow the same roadmap, vertex for vertex.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "regrip/collision/world.hpp"
#include "regrip/roadmap/graph.hpp"
#include "regrip/roadmap/grow.hpp"
#include "regrip/roadmap/samplers.hpp"
#include "regrip/scene/keyframes.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::roadmap {

/// A problem's own start and goal as a query (growth without an operator,
/// docs/roadmap.md): grown in the problem's world, so that the roadmap gains a
/// route that avoids its obstacles (RoadmapGrower::grow, `problem_world`).
struct ProblemQuery {
  std::string name;
  Configuration start, goal;
  /// The scene's world with the problem's obstacles; null when it has none.
  std::shared_ptr<const collision::CollisionWorld> world;
};

/// Every problem of `puzzle` as a query, in problems.yaml order; a problem with
/// obstacles gets its own world (Puzzle::worldFor). What `roadmap build --problems`
/// and `bench growth` grow from.
std::vector<ProblemQuery> problemQueries(const scene::Puzzle& puzzle);

/// The queries of one growth session.
struct GrowQueries {
  std::vector<scene::KeyframeChain> chains;  ///< operator queries, grown first, in order
  std::string file;                          ///< the queries file the chains came from (named in errors)
  /// Problem queries, after the chains: round after round over the problems the
  /// roadmap does not yet join, at most `problem_rounds` rounds (and within
  /// `time_s`). Each round draws new random numbers, so a failed query is retried.
  std::vector<ProblemQuery> problems;
  int problem_rounds = 1;
  int random = 0;  ///< random queries after the problems; >= 0
  SamplerKind sampler = SamplerKind::kGaussian;
  /// Wall-time limit of the whole session [s]; 0: none. It caps each planner call
  /// too, so the session ends within about a second of it. A session that reaches
  /// it is not repeatable to the vertex (the machine's speed decided where it
  /// stopped); one that ends earlier is.
  double time_s = 0;

  /// Queries in a first pass: one per consecutive keyframe pair, one per problem,
  /// plus `random` (later problem rounds add to it).
  int count() const;
  /// Every keyframe must be a valid configuration of `world`, every problem's
  /// start and goal one of its own world.
  /// @throws InputError(file, "chains[c].frames[k]") for the first invalid one
  /// (InputError(file, "random") for a negative count, "problems.<name>.start" or
  /// ".goal" for an invalid problem endpoint).
  void validate(const collision::CollisionWorld& world) const;
};

/// One completed query, as reported to the caller.
struct GrowStep {
  std::string label;  ///< "<chain name> k->k+1", "problem <name>" (", round r" after the first) or "random i" (1-based)
  int index = 0;      ///< 1-based among the session's queries
  int total = 0;      ///< GrowQueries::count()
  GrowResult result;
};

/// Called after every completed query with the graph holding its result: commit
/// it (RoadmapStore::saveGraph, one transaction), report progress.
using GrowCallback = std::function<void(const Graph& graph, const GrowStep& step)>;

enum class GrowSessionStatus {
  kCompleted,         ///< every query was grown
  kCancelled,         ///< `cancel` was set: the query under way was dropped (not reported)
  kSamplerExhausted,  ///< the sampler found no valid configuration: random growth stopped early
  kTimeUp,            ///< GrowQueries::time_s was reached
};
const char* toString(GrowSessionStatus s);

struct GrowSessionResult {
  GrowSessionStatus status = GrowSessionStatus::kCompleted;
  int done = 0;   ///< queries completed (and reported)
  int total = 0;  ///< GrowQueries::count() and the later problem rounds
  /// The problems the roadmap joins (in their own worlds) at the end, and those it
  /// does not, in GrowQueries::problems order.
  std::vector<std::string> joined, unjoined;
  double seconds = 0;  ///< wall time of the session
};

/// Grows `graph` in `world` (the fixed object alone) with `params`: validates the
/// queries first (nothing is grown when one is invalid), then runs Algorithm 1 on
/// each chain's consecutive keyframes, then on `random` pairs of samples, calling
/// `after_each` after every completed query. A set `cancel` stops the session
/// between queries and inside a planner call; the query under way is then not
/// reported, and `graph` may hold part of it (what `after_each` committed does not).
/// @throws InputError from GrowQueries::validate.
GrowSessionResult growRoadmap(const collision::CollisionWorld& world, const GrowParams& params, Graph& graph,
                              const GrowQueries& queries, const GrowCallback& after_each = {},
                              const std::atomic<bool>* cancel = nullptr);

}  // namespace regrip::roadmap
