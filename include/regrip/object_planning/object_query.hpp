#pragma once
// One object-level query of a problem (paper section III-C): the problem's
// collision worlds, a lazy plan on the roadmap with the given learned costs, an
// optional shortcut, timings. Used by `regrip plan object` and `regrip bench
// object`, and by the manipulation level for its object paths (paper III-D).
#include <vector>

#include "regrip/collision/world.hpp"
#include "regrip/object_planning/lazy_planner.hpp"
#include "regrip/roadmap/graph.hpp"
#include "regrip/roadmap/learned_costs.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::object_planning {

/// The collision worlds of one problem, built once (BVHs are not free to build):
/// the full environment for the query's new edges, the problem's obstacles alone
/// for roadmap edges (the roadmap is valid against the fixed object already: the
/// store's scene hash says for which).
struct ProblemWorlds {
  collision::CollisionWorld full, obstacles;
  ProblemWorlds(const scene::Puzzle& pz, const scene::Problem& problem)
      : full(pz.worldFor(problem)), obstacles(pz.scene.obstacleWorld(problem.obstacles)) {}
};

struct ObjectQueryResult {
  ObjectPlan plan;
  std::vector<Configuration> path;  ///< plan.path, after shortcutting when asked
  double length = 0;                ///< metric length of `path`
  double shortcut_s = 0, total_s = 0;
};

/// Plans problem.start -> problem.goal on `graph` with LazyPlanner(params),
/// bumping and unbumping `costs` in place (the graph is only read), then shortcuts
/// a solved path when `shortcut` is set (OMPL's generator: seed it first with
/// roadmap::seedOmpl for a repeatable result).
/// @throws std::logic_error when `costs` does not fit `graph`.
ObjectQueryResult runObjectQuery(const ProblemWorlds& worlds, const scene::Problem& problem,
                                 const roadmap::Graph& graph, roadmap::LearnedCosts& costs,
                                 const LazyPlannerParams& params, bool shortcut);

}  // namespace regrip::object_planning
