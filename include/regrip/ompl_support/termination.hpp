#pragma once
// When an OMPL solve() stops: a wall-time budget, an optional budget of validity
// checks and an optional cancel flag. A check budget makes a seeded run end at the
// same point on a fast or a slow machine (docs/architecture.md, "Determinism and budgets").
#include <ompl/base/PlannerTerminationCondition.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

namespace regrip::ompl_support {

/// What ended a run first; kNotStopped while it is still running (or when it
/// finished by itself before any budget ran out).
enum class StopReason { kNotStopped, kTime, kCheckBudget, kCancelled };

struct Budget {
  double time_s = 10.0;      ///< wall-time budget in seconds; > 0
  std::uint64_t checks = 0;  ///< validity checks allowed; 0 = no check budget
  /// The running count of validity checks (e.g. CollisionWorld::stateChecks);
  /// required when `checks` > 0. Only its increase since the Termination was made counts.
  std::function<std::uint64_t()> counter = {};
  const std::atomic<bool>* cancel = nullptr;  ///< stops the run when set; may be null
};

/// The termination condition for one solve(). The clock starts and the counter is
/// read when it is constructed. Copies share their state.
class Termination {
 public:
  /// @throws std::logic_error (REGRIP_CHECK) when time_s <= 0 or checks > 0 without a counter.
  explicit Termination(Budget budget);

  /// The condition to pass to ompl::base::Planner::solve / SimpleSetup::solve.
  const ompl::base::PlannerTerminationCondition& condition() const { return condition_; }
  /// The first budget that fired (the condition was evaluated true at least once).
  StopReason reason() const;
  /// Checks counted since construction (0 without a counter).
  std::uint64_t checksUsed() const;

 private:
  struct State;
  std::shared_ptr<State> state_;
  ompl::base::PlannerTerminationCondition condition_;
};

}  // namespace regrip::ompl_support
