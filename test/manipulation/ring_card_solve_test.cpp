// The bundled problems solved end to end for the robot -- roadmap grown from the
// shipped operator queries, zones computed, object path, grasp-sequence search,
// plan extraction -- and every plan checked by the independent validator
// (plan/validate.hpp), which never calls the search's feasibility code.
#include <gtest/gtest.h>

#include "regrip/grasps/setup.hpp"
#include "regrip/grasps/zones.hpp"
#include "regrip/manipulation/solve.hpp"
#include "regrip/ompl_support/seed.hpp"
#include "regrip/plan/validate.hpp"
#include "regrip/roadmap/grow_session.hpp"
#include "regrip/scene/keyframes.hpp"

namespace regrip::manipulation {
namespace {

class RingCardRobotSolve : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (puzzle_) return;  // one set-up for both suites of this file
    ompl_support::seedOmpl(1);
    puzzle_ = new scene::Puzzle(scene::loadPuzzle(scene::bundledPuzzleDir()));
    robot_ = new grasps::PuzzleRobot(grasps::loadPuzzleRobot(*puzzle_));
    const auto world = puzzle_->scene.world();
    graph_ = new roadmap::Graph(world.metric());
    roadmap::GrowQueries q;
    q.file = (scene::bundledPuzzleDir() / "queries.yaml").string();
    q.chains = scene::loadQueries(q.file);
    roadmap::growRoadmap(world, roadmap::GrowParams{}, *graph_, q);
    const grasps::GraspChecker checker(robot_->model, robot_->X_WR, world, robot_->grasps);
    const auto z = grasps::computeZones(checker, *graph_, {});
    zones_ = new grasps::ZoneTable(grasps::ZoneTable::fromRecords(
        z.records, graph_->vertexCount(), int(robot_->model->arms().size()), int(robot_->grasps.grasps.size())));
  }
  static void TearDownTestSuite() {
    delete zones_;
    delete graph_;
    delete robot_;
    delete puzzle_;
    zones_ = nullptr;
    graph_ = nullptr;
    robot_ = nullptr;
    puzzle_ = nullptr;
  }

  static SolveResult solveProblem(const std::string& name, const SolveParams& params = {}) {
    const scene::Problem& problem = puzzle_->problems.get(name);
    roadmap::LearnedCosts costs = roadmap::LearnedCosts::zeros(*graph_);
    return solve({*puzzle_, problem, *robot_, *graph_, *zones_}, costs, params);
  }

  static plan::ValidationReport validate(const plan::Plan& p, const std::string& name) {
    const scene::Problem& problem = puzzle_->problems.get(name);
    const auto world = puzzle_->worldFor(problem);
    plan::ValidationInputs in;
    in.model = robot_->model;
    in.X_WR = robot_->X_WR;
    in.world = &world;
    in.start = problem.start;
    in.goal = problem.goal;
    for (const auto& g : robot_->grasps.grasps) in.grasps[g.id] = g.grasp_pose;
    in.puzzle = {puzzle_->scene.name, puzzle_->scene.geometryHash()};
    in.problem = problem.name;
    return plan::validatePlan(p, in);
  }

  static scene::Puzzle* puzzle_;
  static grasps::PuzzleRobot* robot_;
  static roadmap::Graph* graph_;
  static grasps::ZoneTable* zones_;
};
scene::Puzzle* RingCardRobotSolve::puzzle_ = nullptr;
grasps::PuzzleRobot* RingCardRobotSolve::robot_ = nullptr;
roadmap::Graph* RingCardRobotSolve::graph_ = nullptr;
grasps::ZoneTable* RingCardRobotSolve::zones_ = nullptr;

// Who holds at each point, as the list of arm names.
std::vector<std::string> holders(const plan::PlanPoint& p) {
  std::vector<std::string> h;
  for (const auto& x : p.holding) h.push_back(x.arm);
  return h;
}

void expectWellFormed(const plan::Plan& p, const SolveResult& r) {
  ASSERT_FALSE(p.points.empty());
  EXPECT_TRUE(p.points.front().holding.empty());
  EXPECT_TRUE(p.points.back().holding.empty());
  // Switches: the points where an arm starts holding; the first grasp counts (paper Table I).
  int switches = 0;
  for (std::size_t i = 1; i < p.points.size(); ++i)
    for (const auto& a : holders(p.points[i])) {
      const auto before = holders(p.points[i - 1]);
      switches += std::find(before.begin(), before.end(), a) == before.end();
    }
  EXPECT_EQ(switches, r.switches);
  EXPECT_EQ(p.summary.grasp_switches, r.switches);
  EXPECT_GE(r.switches, 1);
}

class EveryProblem : public RingCardRobotSolve, public ::testing::WithParamInterface<const char*> {};

TEST_P(EveryProblem, IsSolvedAndItsPlanValidates) {
  const auto r = solveProblem(GetParam());
  ASSERT_TRUE(r.solved()) << r.outcome.reason;
  expectWellFormed(r.plan, r);
  const auto v = validate(r.plan, GetParam());
  EXPECT_TRUE(v.valid) << v.str();
}

INSTANTIATE_TEST_SUITE_P(RingCard, EveryProblem, ::testing::Values("change", "flip", "dhook", "change_obstacle"),
                         [](const auto& info) { return std::string(info.param); });

TEST_F(RingCardRobotSolve, MAllAndMEightBothSolveChange) {
  SolveParams all;
  all.loop.search.m = 0;
  const auto a = solveProblem("change", all);
  const auto b = solveProblem("change");
  ASSERT_TRUE(a.solved()) << a.outcome.reason;
  ASSERT_TRUE(b.solved()) << b.outcome.reason;
  // m = 8 tests at most as many grasps as m = all on the same first path.
  EXPECT_LE(b.grasps_tested, a.grasps_tested);
}

// Candidates evaluated on 2 threads (SearchParams::threads) give what 1 thread gives:
// every model call answers from its own seed (grasp_layer_model.hpp), and the
// search takes results in rank order, not in the order threads finish. dhook needs
// the most hand-offs of the bundled problems, so most selection points.
TEST_F(RingCardRobotSolve, TwoThreadsGiveTheSameHoldsAndPlanAsOne) {
  std::vector<SolveResult> runs;
  for (int threads : {1, 2}) {
    SolveParams p;
    p.loop.search.threads = threads;
    ompl_support::seedOmpl(1);  // arm planning draws from OMPL's generator
    runs.push_back(solveProblem("dhook", p));
    ASSERT_TRUE(runs.back().solved()) << threads << " threads: " << runs.back().outcome.reason;
  }
  const auto& a = runs[0].outcome.holds;
  const auto& b = runs[1].outcome.holds;
  ASSERT_GE(a.size(), 2u);  // at least one hand-off
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].arm, b[i].arm) << i;
    EXPECT_EQ(a[i].grasp, b[i].grasp) << i;
    EXPECT_EQ(a[i].from, b[i].from) << i;
    EXPECT_EQ(a[i].to, b[i].to) << i;
  }
  EXPECT_EQ(runs[0].grasps_tested, runs[1].grasps_tested);
  EXPECT_TRUE(runs[0].plan.points == runs[1].plan.points);
}

}  // namespace
}  // namespace regrip::manipulation
