#include "regrip/object_planning/object_query.hpp"

#include <chrono>

#include "regrip/core/path.hpp"

namespace regrip::object_planning {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

ObjectQueryResult runObjectQuery(const ProblemWorlds& worlds, const scene::Problem& problem,
                                 const roadmap::Graph& graph, roadmap::LearnedCosts& costs,
                                 const LazyPlannerParams& params, bool shortcut) {
  const auto t0 = Clock::now();
  const WorldOracle roadmapOracle(worlds.obstacles), queryOracle(worlds.full);
  const LazyPlanner planner(params);
  ObjectQueryResult r;
  r.plan = planner.plan(graph, costs, roadmapOracle, queryOracle, problem.start, problem.goal);
  r.path = r.plan.path;
  if (r.plan.solved() && shortcut) {
    const auto t = Clock::now();
    r.path = shortcutPath(worlds.full, r.path);
    r.shortcut_s = since(t);
  }
  r.length = pathLength(worlds.full.metric(), r.path);
  r.total_s = since(t0);
  return r;
}

}  // namespace regrip::object_planning
