#include "regrip/roadmap/ompl_adapter.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <iomanip>
#include <sstream>

#include "regrip/core/interpolation.hpp"
#include "regrip/ompl_support/termination.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace regrip::roadmap {

namespace {

/// Motion validity by our collision world, at the scene's resolution.
class WorldMotionValidator : public ob::MotionValidator {
 public:
  WorldMotionValidator(ob::SpaceInformation* si, const collision::CollisionWorld& world)
      : ob::MotionValidator(si), world_(world) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = world_.isMotionValid(fromState(s1), fromState(s2));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& lastValid) const override {
    const Configuration a = fromState(s1), b = fromState(s2);
    const double t = world_.validFraction(a, b);
    if (t >= 1.0) {
      ++valid_;
      return true;
    }
    if (lastValid.first) toState(interpolate(a, b, t), lastValid.first);
    lastValid.second = t;
    ++invalid_;
    return false;
  }

 private:
  const collision::CollisionWorld& world_;
};

}  // namespace

std::shared_ptr<ob::SpaceInformation> makeSpaceInformation(const collision::CollisionWorld& world) {
  auto space = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, world.workspaceMin()[i]);
    bounds.setHigh(i, world.workspaceMax()[i]);
  }
  space->setBounds(bounds);
  space->setSubspaceWeight(0, 1.0);
  space->setSubspaceWeight(1, 2.0 * world.metric().L());
  // Used by planners only to size their steps; validity is ours (below).
  space->setLongestValidSegmentFraction(world.resolution() / space->getMaximumExtent());
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&world](const ob::State* s) { return world.isValid(fromState(s)); });
  si->setMotionValidator(std::make_shared<WorldMotionValidator>(si.get(), world));
  si->setup();
  return si;
}

Configuration fromState(const ob::State* state) {
  const auto* s = state->as<ob::SE3StateSpace::StateType>();
  const auto& r = s->rotation();
  return {Eigen::Vector3d(s->getX(), s->getY(), s->getZ()), Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized()};
}

void toState(const Configuration& X, ob::State* state) {
  auto* s = state->as<ob::SE3StateSpace::StateType>();
  s->setXYZ(X.p.x(), X.p.y(), X.p.z());
  auto& r = s->rotation();
  r.w = X.q.w();
  r.x = X.q.x();
  r.y = X.q.y();
  r.z = X.q.z();
}

OmplRun runOmplPlanner(const collision::CollisionWorld& world, const Configuration& start, const Configuration& goal,
                       const std::string& planner, double time_budget_s, std::uint64_t check_budget,
                       const std::atomic<bool>* cancel) {
  return runOmplPlanner(
      world, start, goal,
      OmplRunOptions{.planner = planner, .time_s = time_budget_s, .checks = check_budget, .cancel = cancel});
}

OmplRun runOmplPlanner(const collision::CollisionWorld& world, const Configuration& start, const Configuration& goal,
                       const OmplRunOptions& options) {
  const std::string& planner = options.planner;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto si = makeSpaceInformation(world);
  og::SimpleSetup ss(si);
  ob::ScopedState<ob::SE3StateSpace> s(si->getStateSpace()), g(si->getStateSpace());
  toState(start, s.get());
  toState(goal, g.get());
  ss.setStartAndGoalStates(s, g);
  ss.setPlanner(ompl_support::makePlanner(si, planner));
  if (options.range > 0 && ss.getPlanner()->params().hasParam("range")) {
    std::ostringstream range;  // all digits: a puzzle in kilometres or microns keeps its range
    range << std::setprecision(17) << options.range;
    ss.getPlanner()->params().setParam("range", range.str());
  }
  ss.setup();
  const auto t0 = std::chrono::steady_clock::now();
  const ompl_support::Termination termination({.time_s = options.time_s,
                                               .checks = options.checks,
                                               .counter = [&world] { return world.stateChecks(); },
                                               .cancel = options.cancel});
  const ob::PlannerStatus status = ss.solve(termination.condition());
  OmplRun run;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.state_checks = termination.checksUsed();
  run.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (run.solved)
    for (const ob::State* st : ss.getSolutionPath().getStates()) run.path.push_back(fromState(st));
  return run;
}

}  // namespace regrip::roadmap
