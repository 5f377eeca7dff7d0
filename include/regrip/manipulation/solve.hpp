#pragma once
// One manipulation query end to end (paper III-C, III-D; docs/architecture.md,
// "solve"): the query loop of query_loop.hpp on the real world -- object paths
// from the lazy planner on the roadmap with the learned costs, the search on the
// robot's grasp model (grasp_layer_model.hpp), plan extraction (extraction.hpp).
// Costs are bumped and unbumped in the caller's LearnedCosts; persisting them
// (`regrip solve --learn`) is the caller's choice.
#include <string>
#include <vector>

#include "regrip/grasps/setup.hpp"
#include "regrip/grasps/suggestions.hpp"
#include "regrip/manipulation/extraction.hpp"
#include "regrip/manipulation/grasp_layer_model.hpp"
#include "regrip/manipulation/query_loop.hpp"
#include "regrip/object_planning/lazy_planner.hpp"
#include "regrip/plan/plan.hpp"
#include "regrip/roadmap/learned_costs.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::manipulation {

struct SolveParams {
  QueryLoopParams loop;                       ///< m, dead ends, object paths, time budget, unbumps
  GraspLayerModelParams model;                ///< k, seed, reach filter
  ExtractionParams extraction;                ///< arm motions, timing
  object_planning::LazyPlannerParams object;  ///< the object path and the cost bumps' q and r
  /// @throws InputError naming the field for an invalid value.
  void validate() const;
};

/// What a query needs: the puzzle and problem, the robot, the roadmap and its zones.
struct SolveInputs {
  const scene::Puzzle& puzzle;
  const scene::Problem& problem;
  const grasps::PuzzleRobot& robot;
  const roadmap::Graph& graph;
  const grasps::ZoneTable& zones;
};

struct [[nodiscard]] SolveResult {
  QueryOutcome outcome;  ///< status, reason, every object path tried
  plan::Plan plan;       ///< when solved: complete, its summary filled
  /// The paper's three stages over all object paths (Table I), and the whole query [s].
  double puzzle_plan_s = 0, grasp_selection_s = 0, plan_extraction_s = 0, total_s = 0;
  int dead_ends = 0, grasps_tested = 0, switches = 0;
  /// Extracted plans the validator refused (each a failed switch the search went past).
  int validation_failures = 0;
  /// Solved only with a plan the independent validator passed (plan/validate.hpp).
  bool solved() const { return outcome.solved(); }
};

/// Solves one problem. OMPL's global generator must be seeded once per process
/// before (roadmap::seedOmpl) for a repeatable plan.
SolveResult solve(const SolveInputs& in, roadmap::LearnedCosts& costs, const SolveParams& params = {});

}  // namespace regrip::manipulation
