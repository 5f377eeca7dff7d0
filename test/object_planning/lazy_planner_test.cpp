// Lazy search with vertex costs against a scripted validity oracle: no collision
// checking, exact expectations (as MoveIt Task Constructor tests its search).
#include <gtest/gtest.h>

#include <set>

#include "regrip/object_planning/lazy_planner.hpp"

namespace regrip::object_planning {
namespace {

using roadmap::Graph;
using roadmap::VertexId;

Configuration at(double x, double y) { return {{x, y, 0}, Eigen::Quaterniond::Identity()}; }

/// Invalid where the script says so; counts what it was asked.
class ScriptedOracle : public ValidityOracle {
 public:
  std::set<std::pair<long, long>> bad_states;  // positions in mm
  std::set<std::pair<std::pair<long, long>, std::pair<long, long>>> bad_motions;
  mutable int state_calls = 0, motion_calls = 0;
  static std::pair<long, long> key(const Configuration& X) { return {std::lround(X.p.x() * 1000), std::lround(X.p.y() * 1000)}; }
  bool stateValid(const Configuration& X) const override {
    ++state_calls;
    return !bad_states.count(key(X));
  }
  bool motionValid(const Configuration& a, const Configuration& b) const override {
    ++motion_calls;
    return !bad_motions.count({key(a), key(b)}) && !bad_motions.count({key(b), key(a)});
  }
};

// A ladder: bottom row y = 0 (short way), top row y = 0.1 (long way round).
//   4 --- 5 --- 6 --- 7
//   |                 |
//   0 --- 1 --- 2 --- 3
Graph ladder() {
  Graph g(Metric(0.01));
  for (int i = 0; i < 4; ++i) g.addVertex(at(0.1 * i, 0));
  for (int i = 0; i < 4; ++i) g.addVertex(at(0.1 * i, 0.1));
  for (int i = 0; i < 3; ++i) {
    g.addEdge(i, i + 1);
    g.addEdge(4 + i, 5 + i);
  }
  g.addEdge(0, 4);
  g.addEdge(3, 7);
  return g;
}

LazyPlannerParams params() {
  LazyPlannerParams p;
  p.connect_k = 1;
  p.connect_radius = 0.05;
  p.bump_height = 0.2;
  p.bump_radius = 0.05;
  return p;
}

TEST(LazyPlanner, TakesTheShortestPathWhenAllIsValid) {
  Graph g = ladder();
  ScriptedOracle o;
  const auto r = LazyPlanner(params()).plan(g, o, at(-0.01, 0), at(0.31, 0));
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.vertices, (std::vector<VertexId>{0, 1, 2, 3}));
  EXPECT_EQ(r.stats.candidates, 1);
  EXPECT_EQ(r.stats.vertices_checked, 4);
  EXPECT_NEAR(r.length, 0.32, 1e-12);
}

TEST(LazyPlanner, AvoidsAnInvalidEdge) {
  Graph g = ladder();
  ScriptedOracle o;
  o.bad_motions.insert({{100, 0}, {200, 0}});  // edge 1-2
  LazyPlannerParams p = params();
  p.unbump_on_success = false;
  const auto r = LazyPlanner(p).plan(g, o, at(-0.01, 0), at(0.31, 0));
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.vertices, (std::vector<VertexId>{0, 4, 5, 6, 7, 3}));
  EXPECT_EQ(r.stats.invalid_edges, 1);
  EXPECT_EQ(r.stats.candidates, 2);
  // The invalid edge bumps around its first invalid state (the scripted oracle
  // says: its middle), so vertices 1 and 2 are bumped alike.
  EXPECT_EQ(r.stats.bumps, 1);
  EXPECT_GT(g.cost(1), 0.0);
  EXPECT_NEAR(g.cost(1), g.cost(2), 1e-12);
}

TEST(LazyPlanner, AvoidsAnInvalidVertexAndBumpsAroundIt) {
  Graph g = ladder();
  ScriptedOracle o;
  o.bad_states.insert({200, 0});  // vertex 2
  LazyPlannerParams p = params();
  p.unbump_on_success = false;  // see the bump alone
  const LazyPlanner planner(p);
  const auto r = planner.plan(g, o, at(-0.01, 0), at(0.31, 0));
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.vertices, (std::vector<VertexId>{0, 4, 5, 6, 7, 3}));
  EXPECT_EQ(r.stats.invalid_vertices, 1);
  // c_b(x, y) = q / (1 + (d(x, y) / r)^2) on every vertex x, y = vertex 2.
  for (VertexId x = 0; x < g.vertexCount(); ++x) {
    const double d = g.metric()(g.vertex(x), g.vertex(2)) / p.bump_radius;
    EXPECT_NEAR(g.cost(x), p.bump_height / (1 + d * d), 1e-12) << x;
  }
  EXPECT_NEAR(g.cost(2), p.bump_height, 1e-12);
}

TEST(LazyPlanner, FlagsResetAfterTheQueryCostsDoNot) {
  Graph g = ladder();
  ScriptedOracle blocked;
  blocked.bad_states.insert({200, 0});
  LazyPlannerParams p = params();
  p.unbump_on_success = false;
  p.bump_height = 0.01;  // small: learned costs alone should not change the route
  const LazyPlanner planner(p);
  ASSERT_TRUE(planner.plan(g, blocked, at(-0.01, 0), at(0.31, 0)).solved());
  // The obstacle is gone: the next query checks vertex 2 afresh and uses it again.
  ScriptedOracle clear;
  const auto r = planner.plan(g, clear, at(-0.01, 0), at(0.31, 0));
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.vertices, (std::vector<VertexId>{0, 1, 2, 3}));
  EXPECT_GT(g.cost(2), 0.0);  // but what was learned persists
}

TEST(LazyPlanner, LearnedCostsSteerLaterQueries) {
  Graph g = ladder();
  LazyPlannerParams p = params();
  p.unbump_on_success = false;
  p.bump_height = 1.0;  // heavy: the region around vertex 2 becomes expensive
  const LazyPlanner planner(p);
  ScriptedOracle blocked;
  blocked.bad_states.insert({200, 0});
  ASSERT_TRUE(planner.plan(g, blocked, at(-0.01, 0), at(0.31, 0)).solved());
  ScriptedOracle clear;
  const auto r = planner.plan(g, clear, at(-0.01, 0), at(0.31, 0));
  EXPECT_EQ(r.vertices, (std::vector<VertexId>{0, 4, 5, 6, 7, 3}));  // avoids the costly region
  EXPECT_EQ(r.stats.candidates, 1);
}

// Two routes between the same two vertices: a direct edge and a detour. Bumping
// vertices alone raises both routes alike; the edge's own cost is what lets a
// later query avoid the blocked edge at once.
TEST(LazyPlanner, LearnedEdgeCostReroutesWhenRoutesShareEndpoints) {
  Graph g(Metric(0.01));
  const auto a = g.addVertex(at(0, 0)), b = g.addVertex(at(0.1, 0));
  const auto c = g.addVertex(at(0.0, 0.1)), d = g.addVertex(at(0.1, 0.1));
  g.addEdge(a, b);  // edge 0: direct, blocked
  g.addEdge(a, c);
  g.addEdge(c, d);
  g.addEdge(d, b);  // the detour: 0.3 long against 0.1
  ScriptedOracle blocked;
  blocked.bad_motions.insert({{0, 0}, {100, 0}});
  LazyPlannerParams p = params();
  p.bump_height = 0.5;
  p.bump_radius = 0.02;
  const LazyPlanner planner(p);
  const auto first = planner.plan(g, blocked, at(-0.01, 0), at(0.11, 0));
  ASSERT_TRUE(first.solved());
  EXPECT_EQ(first.stats.candidates, 2);
  // Bumped by q = 0.5 at its first invalid state (the scripted oracle says: its
  // middle); the detour's success unbumps only the detour's own edges.
  EXPECT_NEAR(g.edge(0).cost, 0.5, 1e-12);
  EXPECT_EQ(g.edge(1).cost, 0.0);
  const auto second = planner.plan(g, blocked, at(-0.01, 0), at(0.11, 0));
  ASSERT_TRUE(second.solved());
  EXPECT_EQ(second.stats.candidates, 1);  // learned: straight round the detour
  EXPECT_EQ(second.vertices, (std::vector<VertexId>{a, c, d, b}));
}

TEST(LazyPlanner, UnbumpLowersCostsButNeverBelowZero) {
  Graph g = ladder();
  LazyPlannerParams p = params();
  const LazyPlanner planner(p);
  planner.bump(g, g.vertex(1), +1.0);
  const double before = g.cost(1);
  planner.bump(g, g.vertex(2), -1.0);
  EXPECT_LT(g.cost(1), before);
  planner.bump(g, g.vertex(1), -1.0);
  planner.bump(g, g.vertex(1), -1.0);
  for (VertexId x = 0; x < g.vertexCount(); ++x) EXPECT_GE(g.cost(x), 0.0);
  for (const auto& e : g.edges()) EXPECT_GE(e.cost, 0.0);
  EXPECT_EQ(g.cost(1), 0.0);
  // A successful query unbumps around its path's vertices.
  planner.bump(g, g.vertex(2), +1.0);
  const double bumped = g.cost(2);
  ScriptedOracle clear;
  ASSERT_TRUE(planner.plan(g, clear, at(-0.01, 0), at(0.31, 0)).solved());
  EXPECT_LT(g.cost(2), bumped);
}

TEST(LazyPlanner, ReportsUnreachableGoalAndUnconnectedStart) {
  Graph g = ladder();
  ScriptedOracle o;
  o.bad_states.insert({300, 0});  // the goal's only neighbour
  EXPECT_EQ(LazyPlanner(params()).plan(g, o, at(-0.01, 0), at(0.31, 0)).status, ObjectPlanStatus::kNoPath);
  EXPECT_EQ(LazyPlanner(params()).plan(g, o, at(-0.5, 0), at(0.31, 0)).status, ObjectPlanStatus::kStartNotConnected);
  EXPECT_EQ(LazyPlanner(params()).plan(g, o, at(-0.01, 0), at(0.9, 0)).status, ObjectPlanStatus::kGoalNotConnected);
}

TEST(LazyPlanner, EdgeWeightsCombineLengthAndMeanVertexCost) {
  // Two routes: a direct edge 0-1 through a costly vertex pair, or a detour.
  Graph g(Metric(0.01));
  const auto a = g.addVertex(at(0, 0)), b = g.addVertex(at(0.1, 0)), c = g.addVertex(at(0.05, 0.05));
  g.addEdge(a, b);
  g.addEdge(a, c);
  g.addEdge(c, b);
  LazyPlannerParams p = params();
  p.unbump_on_success = false;
  ScriptedOracle o;
  // w(a,b) = 0.1 + (c_a + c_b)/2; detour = 2 * 0.0707 + c_a/2 + c_c + c_b/2.
  g.setCost(c, 0.05);  // detour 0.1414 + 0.05 > 0.1: direct
  EXPECT_EQ(LazyPlanner(p).plan(g, o, at(-0.01, 0), at(0.11, 0)).vertices, (std::vector<VertexId>{a, b}));
  g.setCost(c, 0.0);
  p.cost_weight = 0.0;
  EXPECT_EQ(LazyPlanner(p).plan(g, o, at(-0.01, 0), at(0.11, 0)).vertices, (std::vector<VertexId>{a, b}));
  EXPECT_THROW(LazyPlanner(LazyPlannerParams{.connect_k = 0}), std::exception);
}

}  // namespace
}  // namespace regrip::object_planning
