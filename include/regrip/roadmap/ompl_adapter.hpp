#pragma once
// A thin adapter between regrip's object level and OMPL 1.5: the SE(3) state
// space of the movable object, weighted so OMPL's distance is our Metric, with
// our state and motion validity. OMPL's shared pointers stay in here (docs/architecture.md, "Conventions").
// Planner names, budgets and seeding are the ompl_support layer's, for every
// state space (docs/architecture.md).
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "regrip/collision/world.hpp"
#include "regrip/ompl_support/planners.hpp"
#include "regrip/ompl_support/seed.hpp"

namespace ompl::base {
class SpaceInformation;
class State;
}  // namespace ompl::base

namespace regrip::roadmap {

/// The planners `regrip bench ompl` and RunPlanner (Algorithm 1) can use: the
/// names of ompl_support::plannerNames(), under the roadmap's older name.
inline const std::vector<std::string>& omplPlannerNames() { return ompl_support::plannerNames(); }
using ompl_support::seedOmpl;

/// The space information for the movable object of `world`. OMPL's SO(3) distance
/// is acos|<q_a, q_b>| = angle/2, so the SO(3) subspace gets weight 2L: OMPL's
/// distance then equals Metric::operator() exactly. The world must outlive it.
std::shared_ptr<ompl::base::SpaceInformation> makeSpaceInformation(const collision::CollisionWorld& world);

Configuration fromState(const ompl::base::State* state);
void toState(const Configuration& X, ompl::base::State* state);

struct OmplRun {
  bool solved = false;              ///< an exact solution was found within the budget
  double seconds = 0;               ///< wall time of solve()
  std::uint64_t state_checks = 0;   ///< collision checks (states) made by this run
  std::vector<Configuration> path;  ///< empty unless solved
};

/// How one OMPL run is made and bounded (runOmplPlanner).
struct OmplRunOptions {
  std::string planner = "RRTConnect";
  double time_s = 10.0;      ///< wall-time budget [s]
  std::uint64_t checks = 0;  ///< collision-check budget; 0: none
  /// The planner's "range" (longest tree step) [metric units, m], for planners
  /// that have one; 0 keeps OMPL's default, a fifth of the space's extent -- far
  /// longer than a cage around a fixed object, so most steps fail in a narrow
  /// passage (docs/roadmap.md, "Growth without an operator").
  double range = 0;
  const std::atomic<bool>* cancel = nullptr;
};

/// One run of an OMPL planner on the object-only problem start -> goal in
/// `world`, within a wall-time budget and, when `check_budget` > 0, a budget of
/// collision checks (which makes a seeded run repeatable on any machine). A set
/// `cancel` flag stops it too.
/// @throws std::invalid_argument for an unknown planner name.
OmplRun runOmplPlanner(const collision::CollisionWorld& world, const Configuration& start, const Configuration& goal,
                       const std::string& planner, double time_budget_s, std::uint64_t check_budget = 0,
                       const std::atomic<bool>* cancel = nullptr);
OmplRun runOmplPlanner(const collision::CollisionWorld& world, const Configuration& start, const Configuration& goal,
                       const OmplRunOptions& options);

}  // namespace regrip::roadmap
