// The ompl_support layer on a state space that is neither SE(3) nor a robot's: a
// unit square with a wall, as arm_planning will use it for an arm's joints.
#include <gtest/gtest.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <atomic>
#include <cstdint>
#include <stdexcept>

#include "regrip/ompl_support/planners.hpp"
#include "regrip/ompl_support/termination.hpp"

namespace regrip::ompl_support {
namespace {

namespace ob = ompl::base;

/// [0, 1]^2 with a wall x in [0.45, 0.55], y < 0.9; counts its validity checks.
struct WallSquare {
  std::shared_ptr<ob::SpaceInformation> si;
  std::shared_ptr<std::atomic<std::uint64_t>> checks = std::make_shared<std::atomic<std::uint64_t>>(0);

  WallSquare() {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([c = checks](const ob::State* s) {
      ++*c;
      const double* q = s->as<ob::RealVectorStateSpace::StateType>()->values;
      return !(q[0] > 0.45 && q[0] < 0.55 && q[1] < 0.9);
    });
    si->setup();
  }

  std::shared_ptr<ob::ProblemDefinition> problem() const {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::RealVectorStateSpace> a(si->getStateSpace()), b(si->getStateSpace());
    a[0] = 0.1;
    a[1] = 0.1;
    b[0] = 0.9;
    b[1] = 0.1;
    pdef->setStartAndGoalStates(a, b);
    return pdef;
  }
};

TEST(Planners, EveryNameMakesThatPlanner) {
  const WallSquare w;
  ASSERT_EQ(plannerNames().size(), 8u);
  for (const auto& name : plannerNames()) EXPECT_EQ(makePlanner(w.si, name)->getName(), name);
}

TEST(Planners, AnUnknownNameListsTheKnownOnes) {
  const WallSquare w;
  try {
    (void)makePlanner(w.si, "RRTStar");
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown planner 'RRTStar'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("RRTConnect, BiTRRT"), std::string::npos) << e.what();
  }
}

TEST(Termination, ACheckBudgetStopsAfterThatManyChecks) {
  std::uint64_t counter = 100;  // only the increase from here counts
  const Termination t({.time_s = 1e9, .checks = 3, .counter = [&] { return counter; }});
  EXPECT_FALSE(t.condition()());
  counter += 2;
  EXPECT_FALSE(t.condition()());
  EXPECT_EQ(t.checksUsed(), 2u);
  EXPECT_EQ(t.reason(), StopReason::kNotStopped);
  counter += 1;
  EXPECT_TRUE(t.condition()());
  EXPECT_EQ(t.reason(), StopReason::kCheckBudget);
}

TEST(Termination, ACounterWithoutABudgetOnlyCounts) {
  std::uint64_t counter = 0;
  const Termination t({.time_s = 1e9, .checks = 0, .counter = [&] { return counter; }});
  counter = 1'000'000;
  EXPECT_FALSE(t.condition()());
  EXPECT_EQ(t.checksUsed(), 1'000'000u);
}

TEST(Termination, TheCancelFlagStopsItAndSaysSo) {
  std::atomic<bool> cancel{false};
  const Termination t({.time_s = 1e9, .cancel = &cancel});
  EXPECT_FALSE(t.condition()());
  cancel = true;
  EXPECT_TRUE(t.condition()());
  EXPECT_EQ(t.reason(), StopReason::kCancelled);
  cancel = false;  // the first reason stays
  EXPECT_EQ(t.reason(), StopReason::kCancelled);
}

TEST(Termination, TheTimeBudgetEndsItEventually) {
  const Termination t({.time_s = 1e-6});
  while (!t.condition()()) {
  }
  EXPECT_EQ(t.reason(), StopReason::kTime);
}

TEST(Termination, MisuseIsRefused) {
  EXPECT_THROW(Termination({.time_s = 0}), std::logic_error);
  EXPECT_THROW(Termination({.time_s = 1, .checks = 5}), std::logic_error);  // no counter
}

TEST(Termination, ACheckBudgetStopsAPlannerThatCannotFinishInIt) {
  // Around the wall needs far more than 20 checks; the budget, not the clock, ends it.
  const WallSquare w;
  auto planner = makePlanner(w.si, "RRTConnect");
  planner->setProblemDefinition(w.problem());
  planner->setup();
  const Termination t({.time_s = 600, .checks = 20, .counter = [c = w.checks] { return c->load(); }});
  const ob::PlannerStatus status = planner->solve(t.condition());
  EXPECT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(t.reason(), StopReason::kCheckBudget);
  EXPECT_GE(t.checksUsed(), 20u);
}

TEST(Termination, WithEnoughBudgetThePlannerGoesAroundTheWall) {
  const WallSquare w;
  auto planner = makePlanner(w.si, "RRTConnect");
  auto pdef = w.problem();
  planner->setProblemDefinition(pdef);
  planner->setup();
  const Termination t({.time_s = 600, .checks = 1'000'000, .counter = [c = w.checks] { return c->load(); }});
  EXPECT_EQ(planner->solve(t.condition()), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(t.reason(), StopReason::kNotStopped);
}

}  // namespace
}  // namespace regrip::ompl_support
