#include "regrip/ompl_support/termination.hpp"

#include <chrono>
#include <utility>

#include "regrip/core/error.hpp"

namespace regrip::ompl_support {

struct Termination::State {
  Budget budget;
  std::chrono::steady_clock::time_point t0;
  std::uint64_t checks0 = 0;
  // Written by the planner's thread when the condition first holds; read after solve().
  std::atomic<StopReason> reason{StopReason::kNotStopped};

  std::uint64_t used() const { return budget.counter ? budget.counter() - checks0 : 0; }

  StopReason evaluate() const {
    if (budget.cancel && budget.cancel->load(std::memory_order_relaxed)) return StopReason::kCancelled;
    if (budget.checks > 0 && used() >= budget.checks) return StopReason::kCheckBudget;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >= budget.time_s)
      return StopReason::kTime;
    return StopReason::kNotStopped;
  }
};

Termination::Termination(Budget budget) : state_(std::make_shared<State>()), condition_([] { return false; }) {
  REGRIP_CHECK(budget.time_s > 0, "ompl_support::Budget::time_s must be positive");
  REGRIP_CHECK(budget.checks == 0 || budget.counter, "a check budget needs a counter");
  state_->budget = std::move(budget);
  state_->checks0 = state_->budget.counter ? state_->budget.counter() : 0;
  state_->t0 = std::chrono::steady_clock::now();
  // The lambda holds the state by shared pointer, so a copied condition stays valid.
  condition_ = ompl::base::PlannerTerminationCondition([s = state_] {
    const StopReason r = s->evaluate();
    if (r == StopReason::kNotStopped) return false;
    StopReason expected = StopReason::kNotStopped;
    s->reason.compare_exchange_strong(expected, r);
    return true;
  });
}

StopReason Termination::reason() const { return state_->reason.load(); }

std::uint64_t Termination::checksUsed() const { return state_->used(); }

}  // namespace regrip::ompl_support
