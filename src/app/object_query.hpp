#pragma once
// One object-level query from the CLI's point of view: load the store, plan on
// it, optionally shortcut, report. Shared by `plan object` and `bench object`.
#include <nlohmann/json.hpp>
#include <string>

#include "regrip/object_planning/lazy_planner.hpp"
#include "regrip/roadmap/store.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app {

struct ObjectQueryResult {
  object_planning::ObjectPlan plan;
  std::vector<Configuration> path;  ///< after optional shortcutting
  double length = 0;
  double shortcut_s = 0, total_s = 0;
};

/// The collision worlds of one problem, built once (BVHs are not free to build):
/// the full environment for new edges, the obstacles alone for roadmap edges.
struct ProblemWorlds {
  collision::CollisionWorld full, obstacles;
  ProblemWorlds(const scene::Puzzle& pz, const scene::Problem& problem)
      : full(pz.worldFor(problem)), obstacles(pz.scene.obstacleWorld(problem.obstacles)) {}
};

/// Plans start -> goal on `graph` (costs in `graph` are bumped in place).
ObjectQueryResult runObjectQuery(const ProblemWorlds& worlds, const scene::Problem& problem, roadmap::Graph& graph,
                                 const object_planning::LazyPlannerParams& params, bool shortcut);

}  // namespace regrip::app
