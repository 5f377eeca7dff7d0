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

/// Plans `problem` on `graph` in the problem's environment (costs in `graph` are
/// bumped in place).
ObjectQueryResult runObjectQuery(const scene::Puzzle& pz, const scene::Problem& problem, roadmap::Graph& graph,
                                 const object_planning::LazyPlannerParams& params, bool shortcut);

nlohmann::json pathToJson(const std::vector<Configuration>& path);

}  // namespace regrip::app
