// The paper's Tables I and II re-made (paper_tables.hpp): Table II's schedule
// (which runs see the obstacle) and the costs carried from run to run, against a
// scripted query; the claims judged on hand-made runs whose verdicts follow from
// the paper's wording and our documented definitions; the paper's own numbers
// satisfying the paper's Table I claims. No timing is measured: the times below
// are made up.
#include "regrip/manipulation/paper_tables.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "regrip/core/error.hpp"

namespace regrip::manipulation {
namespace {

Configuration at(double x) { return Configuration({x, 0, 0}, Eigen::Quaterniond::Identity()); }

/// A solved run whose object path is tagged by `tag` (its middle point's x).
BenchRun solvedRun(double tag, double selection_s, int paths = 1) {
  BenchRun r;
  r.status = QueryStatus::kSolved;
  r.path = {at(0), at(tag), at(1)};
  r.grasp_selection_s = selection_s;
  r.attempts.resize(paths);
  return r;
}

scene::Problem problem(const std::string& name, double goal_x, int obstacles) {
  scene::Problem p;
  p.name = name;
  p.start = at(-0.05);
  p.goal = at(goal_x);
  for (int i = 0; i < obstacles; ++i) {
    scene::SceneObject o;
    o.name = "block" + std::to_string(i);
    o.role = scene::Role::kObstacle;
    p.obstacles.push_back(o);
  }
  return p;
}

scene::ProblemSet problems(double obstacle_goal_x) {
  scene::ProblemSet ps;
  ps.problems = {problem("change", 0.05, 0), problem("change_obstacle", obstacle_goal_x, 1)};
  return ps;
}

TEST(Table2, ObstacleInRunsThreeToSixAndOneCostTableCarriedThroughAllNine) {
  const Table2Params params;  // the paper's schedule: 9 runs, obstacle in 3-6
  const Table2Scenes scenes = table2Scenes(problems(0.05), params);
  ASSERT_TRUE(scenes.same_ends);
  EXPECT_EQ(scenes.blocked.name, "change");        // change's start and goal ...
  EXPECT_EQ(scenes.blocked.obstacles.size(), 1u);  // ... with change_obstacle's block
  EXPECT_TRUE(scenes.plain.obstacles.empty());

  roadmap::LearnedCosts start;
  start.vertex = {0.0, 0.0};
  start.edge = {0.0};
  std::vector<bool> obstacle_flag;
  std::vector<std::size_t> obstacles_seen;
  std::vector<double> vertex_cost_seen;
  // Every run bumps vertex 0 by 1 and edge 0 by 0.5: what a run finds must be
  // there for the next one (paper IV-B: "we keep vertex costs").
  const Table2Query query = [&](int run, bool obstacle, const scene::Problem& scene, roadmap::LearnedCosts& c) {
    EXPECT_EQ(run, int(obstacle_flag.size()) + 1);
    obstacle_flag.push_back(obstacle);
    obstacles_seen.push_back(scene.obstacles.size());
    vertex_cost_seen.push_back(c.vertex[0]);
    c.vertex[0] += 1.0;
    c.edge[0] += 0.5;
    return solvedRun(obstacle ? 2 : 1, 1.0);
  };
  const Table2 t = runTable2(scenes, start, params, query);

  const std::vector<bool> expected{false, false, true, true, true, true, false, false, false};
  EXPECT_EQ(obstacle_flag, expected);
  EXPECT_EQ(obstacles_seen, (std::vector<std::size_t>{0, 0, 1, 1, 1, 1, 0, 0, 0}));
  EXPECT_EQ(vertex_cost_seen, (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  ASSERT_EQ(t.runs.size(), 9u);
  for (int r = 1; r <= 9; ++r) {
    EXPECT_EQ(t.runs[r - 1].run, r);
    EXPECT_EQ(t.runs[r - 1].obstacle, expected[r - 1]);
    EXPECT_DOUBLE_EQ(t.runs[r - 1].costs_after.vertex_sum, r);  // after run r: r bumps of 1
    EXPECT_DOUBLE_EQ(t.runs[r - 1].costs_after.edge_sum, 0.5 * r);
    EXPECT_EQ(t.runs[r - 1].costs_after.vertices_nonzero, 1);
  }
  EXPECT_DOUBLE_EQ(t.costs.vertex[0], 9.0);
  EXPECT_DOUBLE_EQ(start.vertex[0], 0.0);  // the caller's table is not the one learned in
}

TEST(Table2, ObstacleRunsElsewhereWhenAsked) {
  Table2Params params;
  params.runs = 4;
  params.obstacle_first = 2;
  params.obstacle_last = 3;
  std::vector<bool> seen;
  const auto t = runTable2(table2Scenes(problems(0.05), params), {}, params,
                           [&](int, bool obstacle, const scene::Problem&, roadmap::LearnedCosts&) {
                             seen.push_back(obstacle);
                             return BenchRun{};
                           });
  EXPECT_EQ(seen, (std::vector<bool>{false, true, true, false}));
}

TEST(Table2, DifferentEndsUseTheObstacleProblemAsItIsAndSaySo) {
  const Table2Scenes s = table2Scenes(problems(0.07), Table2Params{});
  EXPECT_FALSE(s.same_ends);
  EXPECT_EQ(s.blocked.name, "change_obstacle");
  EXPECT_DOUBLE_EQ(s.blocked.goal.p.x(), 0.07);
  EXPECT_NE(s.note.find("change_obstacle"), std::string::npos);
}

TEST(Table2, TheBundledChangeAndChangeObstacleShareStartAndGoal) {
  // data/puzzles/ring_card/problems.yaml: both from hole A (x = -0.05) to hole B (x = 0.05).
  const scene::Puzzle pz = scene::loadPuzzle(scene::bundledPuzzleDir());
  const Table2Scenes s = table2Scenes(pz.problems, Table2Params{});
  EXPECT_TRUE(s.same_ends) << s.note;
  EXPECT_EQ(s.blocked.obstacles.size(), pz.problems.get("change_obstacle").obstacles.size());
  EXPECT_DOUBLE_EQ(s.blocked.start.p.x(), -0.05);
  EXPECT_DOUBLE_EQ(s.blocked.goal.p.x(), 0.05);
}

TEST(Table2, AnObstacleProblemWithoutObstaclesIsRefused) {
  Table2Params params;
  params.obstacle_problem = "change";
  EXPECT_THROW((void)table2Scenes(problems(0.05), params), InputError);
}

/// The paper's pattern: runs 1-2 on path 1; run 3 tries 5 paths in 10 s; runs 4-6
/// take path 2 in 2 s; runs 7-9 keep path 2.
std::vector<Table2Run> paperPattern() {
  std::vector<Table2Run> runs;
  for (int r = 1; r <= 9; ++r) {
    Table2Run x;
    x.run = r;
    x.obstacle = r >= 3 && r <= 6;
    x.result = r <= 2 ? solvedRun(1, 1.0) : r == 3 ? solvedRun(2, 10.0, 5) : solvedRun(2, 2.0);
    runs.push_back(x);
  }
  return runs;
}

ClaimStatus statusOf(const std::vector<Claim>& claims, const std::string& id) {
  for (const auto& c : claims)
    if (c.id == id) return c.status;
  ADD_FAILURE() << "no claim " << id;
  return ClaimStatus::kUndecided;
}

TEST(Table2Claims, ThePaperPatternHoldsEveryObservation) {
  const auto claims = table2Claims(paperPattern(), Table2Params{});
  ASSERT_EQ(claims.size(), 4u);
  for (const auto& c : claims) EXPECT_EQ(c.status, ClaimStatus::kHolds) << c.id << ": " << c.detail;
}

TEST(Table2Claims, EachObservationFailsWhenItsRunsDoNotShowIt) {
  auto runs = paperPattern();
  runs[1].result = solvedRun(3, 1.0);  // run 2 on another path than run 1
  EXPECT_EQ(statusOf(table2Claims(runs, {}), "same_path_1_2"), ClaimStatus::kFails);

  runs = paperPattern();
  runs[2].result.attempts.resize(1);  // run 3 tries one object path
  EXPECT_EQ(statusOf(table2Claims(runs, {}), "several_paths_3"), ClaimStatus::kFails);

  runs = paperPattern();
  runs[4].result.plan_extraction_s = 9.0;  // run 5: 2 + 9 = 11 s against run 3's 10 s
  EXPECT_EQ(statusOf(table2Claims(runs, {}), "faster_4_6"), ClaimStatus::kFails);

  // "Much faster" is at most 80 % of run 3's 10 s: 8.5 s is faster, not much faster.
  runs = paperPattern();
  runs[4].result.plan_extraction_s = 6.5;  // run 5: 2 + 6.5 = 8.5 s
  EXPECT_EQ(statusOf(table2Claims(runs, {}), "faster_4_6"), ClaimStatus::kFails);
  runs[4].result.plan_extraction_s = 5.5;  // run 5: 2 + 5.5 = 7.5 s
  EXPECT_EQ(statusOf(table2Claims(runs, {}), "faster_4_6"), ClaimStatus::kHolds);

  runs = paperPattern();
  runs[7].result = solvedRun(1, 1.0);  // run 8 back on run 1's path
  EXPECT_EQ(statusOf(table2Claims(runs, {}), "keeps_path_7_9"), ClaimStatus::kFails);

  runs = paperPattern();
  for (int r = 3; r <= 9; ++r) runs[r - 1].result = solvedRun(1, r == 3 ? 10.0 : 2.0);  // nothing learned
  EXPECT_EQ(statusOf(table2Claims(runs, {}), "keeps_path_7_9"), ClaimStatus::kFails);
}

TEST(Table2Claims, MissingOrUnsolvedRunsLeaveTheirClaimsUndecided) {
  auto runs = paperPattern();
  runs[5].result.status = QueryStatus::kPathsSpent;  // run 6 unsolved
  const auto claims = table2Claims(runs, {});
  EXPECT_EQ(statusOf(claims, "faster_4_6"), ClaimStatus::kUndecided);
  EXPECT_EQ(statusOf(claims, "keeps_path_7_9"), ClaimStatus::kUndecided);
  EXPECT_EQ(statusOf(claims, "same_path_1_2"), ClaimStatus::kHolds);

  runs = paperPattern();
  runs.resize(6);  // no runs after the obstacle
  EXPECT_EQ(statusOf(table2Claims(runs, {}), "keeps_path_7_9"), ClaimStatus::kUndecided);
}

// ---------------------------------------------------------------- Table I

BenchCell cell(const std::string& problem, int m, int solved, double switches, double selection_s) {
  BenchCell c;
  c.problem = problem;
  c.m = m;
  c.summary.runs = 5;
  c.summary.solved = solved;
  c.summary.switches = {switches, 0};
  c.summary.grasp_selection_s = {selection_s, 0};
  return c;
}

TEST(Table1Claims, SimilarMeansWithinOneSwitchOrAQuarterOfTheLarger) {
  const Table1Params params;  // 1 switch or 25 %
  // 2 vs 3: 1 apart (holds); 7 vs 9: 2 apart but 2 <= 0.25 * 9 (holds).
  auto claims = table1Claims(
      {cell("a", 0, 5, 2, 1), cell("a", 8, 5, 3, 0.4), cell("b", 0, 5, 9, 1), cell("b", 8, 5, 7, 0.4)}, params);
  EXPECT_EQ(statusOf(claims, "similar_switches"), ClaimStatus::kHolds);
  // 2 vs 4: 2 apart and 2 > 0.25 * 4.
  claims = table1Claims({cell("a", 0, 5, 2, 1), cell("a", 8, 5, 4, 0.4)}, params);
  EXPECT_EQ(statusOf(claims, "similar_switches"), ClaimStatus::kFails);
}

TEST(Table1Claims, SolvedInBothModesAndTwiceAsFast) {
  const Table1Params params;
  auto claims = table1Claims({cell("a", 0, 5, 2, 1.0), cell("a", 8, 5, 2, 0.5)}, params);
  EXPECT_EQ(statusOf(claims, "solved_both_modes"), ClaimStatus::kHolds);
  EXPECT_EQ(statusOf(claims, "selection_speedup"), ClaimStatus::kHolds);  // exactly 2x
  claims = table1Claims({cell("a", 0, 5, 2, 1.0), cell("a", 8, 4, 2, 0.6)}, params);
  EXPECT_EQ(statusOf(claims, "solved_both_modes"), ClaimStatus::kFails);  // 4 of 5 with m = 8
  EXPECT_EQ(statusOf(claims, "selection_speedup"), ClaimStatus::kFails);  // 1.67x
  claims = table1Claims({cell("a", 0, 5, 2, 1.0)}, params);               // m = 8 not run
  EXPECT_EQ(statusOf(claims, "solved_both_modes"), ClaimStatus::kUndecided);
  EXPECT_EQ(statusOf(claims, "selection_speedup"), ClaimStatus::kUndecided);
}

TEST(Table1Claims, ThePapersOwnNumbersSatisfyThePapersClaims) {
  std::vector<BenchCell> cells;
  for (const auto& row : kPaperTable1) {
    BenchCell c = cell(std::string(row.problem), row.m, 5, row.switches, row.grasp_selection_s.mean);
    cells.push_back(c);
  }
  for (const auto& c : table1Claims(cells, Table1Params{}))
    EXPECT_EQ(c.status, ClaimStatus::kHolds) << c.id << ": " << c.detail;
  // The paper's ratios (Table I): 6.5 / 3.25, 15.63 / 6.71, 25.91 / 11.62.
  EXPECT_DOUBLE_EQ(
      paperTable1Row("change", 0)->grasp_selection_s.mean / paperTable1Row("change", 8)->grasp_selection_s.mean, 2.0);
  EXPECT_EQ(paperTable1Row("dhook", 8)->switches, 13);
  EXPECT_EQ(paperTable1Row("change_obstacle", 8), nullptr);
}

TEST(Bench, MeanAndSampleStandardDeviation) {
  const MeanSd s = meanSd({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(5.0 / 3.0));  // sum of squares 5, n - 1 = 3
  EXPECT_DOUBLE_EQ(meanSd({7}).sd, 0.0);
  EXPECT_DOUBLE_EQ(meanSd({}).mean, 0.0);
}

TEST(Bench, CellSummaryCountsOnlySolvedRuns) {
  std::vector<BenchRun> runs{solvedRun(1, 1.0), solvedRun(1, 3.0), BenchRun{}};
  runs[0].switches = 2;
  runs[1].switches = 4;
  runs[2].grasp_selection_s = 100;  // unsolved: not in the means
  const CellSummary c = summarizeCell(runs);
  EXPECT_EQ(c.runs, 3);
  EXPECT_EQ(c.solved, 2);
  EXPECT_DOUBLE_EQ(c.grasp_selection_s.mean, 2.0);
  EXPECT_DOUBLE_EQ(c.switches.mean, 3.0);
  EXPECT_EQ(c.switches_min, 2);
  EXPECT_EQ(c.switches_max, 4);
}

}  // namespace
}  // namespace regrip::manipulation
