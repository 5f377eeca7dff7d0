// The bundled problems solved end to end for the robot -- roadmap grown from the
// shipped operator queries, zones computed, object path, grasp-sequence search,
// plan extraction -- and every plan checked by the independent validator
// (plan/validate.hpp), which never calls the search's feasibility code.
#include <gtest/gtest.h>

#include "regrip/core/error.hpp"
#include "regrip/grasps/feasibility.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/grasps/zones.hpp"
#include "regrip/manipulation/plan_identity.hpp"
#include "regrip/manipulation/solve.hpp"
#include "regrip/object_planning/object_query.hpp"
#include "regrip/ompl_support/seed.hpp"
#include "regrip/plan/validate.hpp"
#include "regrip/roadmap/grow_session.hpp"
#include "regrip/scene/keyframes.hpp"

namespace regrip::manipulation {
namespace {

// One robot placement of the puzzle and its zones on the shared roadmap.
struct Placement {
  grasps::PuzzleRobot robot;
  grasps::ZoneTable zones;
};

class RingCardRobotSolve : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (puzzle_) return;  // one set-up for every suite of this file
    ompl_support::seedOmpl(1);
    puzzle_ = new scene::Puzzle(scene::loadPuzzle(scene::bundledPuzzleDir()));
    const auto world = puzzle_->scene.world();
    graph_ = new roadmap::Graph(world.metric());
    roadmap::GrowQueries q;
    q.file = (scene::bundledPuzzleDir() / "queries.yaml").string();
    q.chains = scene::loadQueries(q.file);
    roadmap::growRoadmap(world, roadmap::GrowParams{}, *graph_, q);
  }
  static void TearDownTestSuite() {
    delete far_;
    delete front_;
    delete graph_;
    delete puzzle_;
    far_ = front_ = nullptr;
    graph_ = nullptr;
    puzzle_ = nullptr;
  }

  /// The robot of `file` (empty: robot.yaml) with its zones on the roadmap.
  static Placement place(const std::filesystem::path& file) {
    grasps::PuzzleRobot robot = grasps::loadPuzzleRobot(*puzzle_, file);
    const grasps::GraspChecker checker(robot.model, robot.X_WR, puzzle_->scene.world(), robot.grasps);
    const auto z = grasps::computeZones(checker, *graph_, {});
    auto zones = grasps::ZoneTable::fromRecords(z.records, graph_->vertexCount(), int(robot.model->arms().size()),
                                                int(robot.grasps.grasps.size()));
    return {std::move(robot), std::move(zones)};
  }
  /// robot.yaml's placement with its zones, made on first use (the carry tests
  /// need no zones: ctest runs every test in its own process).
  static const Placement& front() {
    if (!front_) front_ = new Placement(place({}));
    return *front_;
  }
  static std::filesystem::path farFile() { return scene::bundledPuzzleDir() / "robot_far.yaml"; }
  /// The second placement (robot_far.yaml) with its zones, made on first use.
  static const Placement& far() {
    if (!far_) far_ = new Placement(place(farFile()));
    return *far_;
  }

  static SolveResult solveProblem(const std::string& name, const SolveParams& params = {},
                                  const Placement* at = nullptr) {
    const Placement& pl = at ? *at : front();
    const scene::Problem& problem = puzzle_->problems.get(name);
    roadmap::LearnedCosts costs = roadmap::LearnedCosts::zeros(*graph_);
    return solve({*puzzle_, problem, pl.robot, *graph_, pl.zones}, costs, params);
  }

  static plan::ValidationReport validate(const plan::Plan& p, const std::string& name,
                                         const grasps::PuzzleRobot* robot = nullptr) {
    const grasps::PuzzleRobot& pr = robot ? *robot : front().robot;
    const scene::Problem& problem = puzzle_->problems.get(name);
    const auto world = puzzle_->worldFor(problem);
    return plan::validatePlan(p, validationInputs(*puzzle_, problem, pr, world));
  }

  static scene::Puzzle* puzzle_;
  static roadmap::Graph* graph_;
  static Placement *front_, *far_;
};
scene::Puzzle* RingCardRobotSolve::puzzle_ = nullptr;
roadmap::Graph* RingCardRobotSolve::graph_ = nullptr;
Placement* RingCardRobotSolve::front_ = nullptr;
Placement* RingCardRobotSolve::far_ = nullptr;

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

// A fault injected into what extraction writes: the object lifted 5 cm out of the
// gripper at one held point, as a bug in the carry would. solve must refuse it with
// its own validator and search on, never report it solved.
void liftAHeldPoint(plan::Plan& p) {
  for (auto& pt : p.points)
    if (!pt.holding.empty()) {
      pt.object.p.z() += 0.05;
      return;
    }
}

TEST_F(RingCardRobotSolve, APlanCorruptedOnceIsRefusedAndTheSearchFindsAnother) {
  SolveParams params;
  int extractions = 0;
  params.extraction.corrupt = [&extractions](plan::Plan& p) {
    if (extractions++ == 0) liftAHeldPoint(p);
  };
  const auto r = solveProblem("change", params);
  ASSERT_TRUE(r.solved()) << r.outcome.reason;
  EXPECT_EQ(r.validation_failures, 1);
  EXPECT_GE(extractions, 2);  // the refused one and the one reported
  const auto v = validate(r.plan, "change");
  EXPECT_TRUE(v.valid) << v.str();
}

TEST_F(RingCardRobotSolve, APlanCorruptedEveryTimeIsNeverReportedSolved) {
  SolveParams params;
  params.loop.max_object_paths = 2;
  int extractions = 0;
  params.extraction.corrupt = [&extractions](plan::Plan& p) {
    ++extractions;
    liftAHeldPoint(p);
  };
  const auto r = solveProblem("change", params);
  EXPECT_FALSE(r.solved());
  EXPECT_GE(extractions, 1);
  EXPECT_EQ(r.validation_failures, extractions);
  EXPECT_TRUE(r.plan.points.empty());
  EXPECT_NE(r.outcome.reason.find("validation"), std::string::npos) << r.outcome.reason;
}

TEST_F(RingCardRobotSolve, ThinnedLinesGiveFewerStopsAndAShorterPlanThatStillValidates) {
  // The same query with tool lines and the carry written through every point
  // (tolerance 0) and thinned (the default): the same grasps, fewer points, so
  // fewer stops and a shorter plan in time, and both plans pass the validator.
  SolveParams every;
  every.extraction.tool_line_tolerance = 0;
  const auto full = solveProblem("change", every);
  const auto thin = solveProblem("change");
  ASSERT_TRUE(full.solved()) << full.outcome.reason;
  ASSERT_TRUE(thin.solved()) << thin.outcome.reason;
  EXPECT_EQ(thin.switches, full.switches);
  EXPECT_LT(thin.plan.points.size(), full.plan.points.size() / 2);
  EXPECT_LT(thin.plan.points.back().time_from_start, full.plan.points.back().time_from_start);
  for (const auto* r : {&full, &thin}) {
    const auto v = validate(r->plan, "change");
    EXPECT_TRUE(v.valid) << v.str();
  }
}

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

// ---- the second placement: hand-offs as in the paper (docs/robot.md, "Placements") ----

/// How far one arm alone carries the ring along the object path `solve` takes
/// first (the lazy planner's from zero costs): the longest followPath from the
/// path's start over every grasp of the arm feasible there (each tried with
/// several IK seeds, so one unlucky IK solution at the start does not decide), and
/// whether one of them reached the goal.
struct SingleArmCarry {
  double path_length = 0;
  std::vector<double> furthest;  ///< per arm [metric units]; 0 when no grasp is feasible at the start
  std::vector<int> feasible_at_start;
  std::vector<bool> reaches_goal;
};

SingleArmCarry singleArmCarry(const scene::Puzzle& puzzle, const std::string& name, const roadmap::Graph& graph,
                              const grasps::PuzzleRobot& robot) {
  const scene::Problem& problem = puzzle.problems.get(name);
  const object_planning::ProblemWorlds worlds(puzzle, problem);
  roadmap::LearnedCosts costs = roadmap::LearnedCosts::zeros(graph);
  const auto q = object_planning::runObjectQuery(worlds, problem, graph, costs, SolveParams{}.object, false);
  REGRIP_CHECK(q.plan.solved(), "the lazy planner finds the object path of " + name);
  const grasps::GraspChecker checker(robot.model, robot.X_WR, worlds.full, robot.grasps);
  grasps::GraspWorkspace ws(checker);
  SingleArmCarry out;
  out.path_length = pathLength(checker.metric(), q.path);
  const int arms = int(robot.model->arms().size());
  out.furthest.assign(arms, 0.0);
  out.feasible_at_start.assign(arms, 0);
  out.reaches_goal.assign(arms, false);
  for (int a = 0; a < arms; ++a)
    for (int g : robot.grasps.forArm(robot.model->arm(a).name)) {
      bool feasible = false;
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        Rng rng(grasps::zoneSeed(seed, 0, a, g));
        const auto f = grasps::followPath(checker, ws, a, g, q.path, 0.0, rng);
        if (f.distance == 0 && f.stop != grasps::Stop::kEndOfPath && f.states == 0) continue;  // infeasible here
        feasible = true;
        out.furthest[a] = std::max(out.furthest[a], f.distance);
        if (f.stop == grasps::Stop::kEndOfPath) out.reaches_goal[a] = true;
      }
      out.feasible_at_start[a] += feasible;
    }
  return out;
}

std::string describe(const SingleArmCarry& c) {
  std::string s = "path length " + std::to_string(c.path_length);
  for (std::size_t a = 0; a < c.furthest.size(); ++a)
    s += "; arm " + std::to_string(a) + ": " + std::to_string(c.feasible_at_start[a]) +
         " grasps feasible at the start, furthest " + std::to_string(c.furthest[a]) +
         (c.reaches_goal[a] ? " (reaches the goal)" : "");
  return s;
}

class FarPlacement : public RingCardRobotSolve, public ::testing::WithParamInterface<const char*> {};

// 0.2 m farther from the card than robot.yaml, an arm is nearly stretched at the
// ring (shoulders 0.85 m from it, reach about 1.0 m): it holds the ring only with
// its tool pointing roughly away from the shoulder, and the ring's quarter turn
// (change) or half turn (flip, dhook) takes every grasp out of that cone before
// the goal (robot_far.yaml). So every solution hands off.
TEST_P(FarPlacement, NoSingleArmCarriesTheRingToTheGoal) {
  const auto c = singleArmCarry(*puzzle_, GetParam(), *graph_, grasps::loadPuzzleRobot(*puzzle_, farFile()));
  int feasible = 0;
  for (std::size_t a = 0; a < c.furthest.size(); ++a) {
    feasible += c.feasible_at_start[a];
    EXPECT_FALSE(c.reaches_goal[a]) << describe(c);
    EXPECT_LT(c.furthest[a], c.path_length) << describe(c);
  }
  EXPECT_GT(feasible, 0) << "some arm must pick the ring up: " << describe(c);
}

INSTANTIATE_TEST_SUITE_P(RingCard, FarPlacement, ::testing::Values("change", "flip", "dhook"),
                         [](const auto& info) { return std::string(info.param); });

// The contrast (issue 10): in front of the card, one arm carries the ring
// through `change` alone.
TEST_F(RingCardRobotSolve, InFrontOneArmCarriesTheRingThroughChange) {
  const auto c = singleArmCarry(*puzzle_, "change", *graph_, grasps::loadPuzzleRobot(*puzzle_));
  EXPECT_TRUE(std::find(c.reaches_goal.begin(), c.reaches_goal.end(), true) != c.reaches_goal.end()) << describe(c);
}

TEST_F(RingCardRobotSolve, FarPlacementSolvesChangeWithAHandOff) {
  const auto r = solveProblem("change", {}, &far());
  ASSERT_TRUE(r.solved()) << r.outcome.reason;
  expectWellFormed(r.plan, r);
  EXPECT_GE(r.switches, 2);  // the first grasp and at least one hand-off
  const auto v = validate(r.plan, "change", &far().robot);
  EXPECT_TRUE(v.valid) << v.str();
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
