// Lazy search with vertex costs against a scripted validity oracle: no collision
// checking, exact expectations (as MoveIt Task Constructor tests its search).
#include "regrip/object_planning/lazy_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace regrip::object_planning {
namespace {

using roadmap::Graph;
using roadmap::LearnedCosts;
using roadmap::VertexId;

Configuration at(double x, double y) { return {{x, y, 0}, Eigen::Quaterniond::Identity()}; }

/// Invalid where the script says so; counts what it was asked.
class ScriptedOracle : public ValidityOracle {
 public:
  std::set<std::pair<long, long>> bad_states;  // positions in mm
  std::set<std::pair<std::pair<long, long>, std::pair<long, long>>> bad_motions;
  mutable int state_calls = 0, motion_calls = 0;
  static std::pair<long, long> key(const Configuration& X) {
    return {std::lround(X.p.x() * 1000), std::lround(X.p.y() * 1000)};
  }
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
  p.unbump_radius = 0.01;
  return p;
}

TEST(LazyPlanner, TakesTheShortestPathWhenAllIsValid) {
  const Graph g = ladder();
  LearnedCosts costs = LearnedCosts::zeros(g);
  ScriptedOracle o;
  const auto r = LazyPlanner(params()).plan(g, costs, o, at(-0.01, 0), at(0.31, 0));
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.vertices, (std::vector<VertexId>{0, 1, 2, 3}));
  EXPECT_EQ(r.stats.candidates, 1);
  EXPECT_EQ(r.stats.vertices_checked, 4);
  EXPECT_NEAR(r.length, 0.32, 1e-12);
}

TEST(LazyPlanner, AvoidsAnInvalidEdge) {
  const Graph g = ladder();
  LearnedCosts costs = LearnedCosts::zeros(g);
  ScriptedOracle o;
  o.bad_motions.insert({{100, 0}, {200, 0}});  // edge 1-2
  LazyPlannerParams p = params();
  p.unbump_on_success = false;
  const auto r = LazyPlanner(p).plan(g, costs, o, at(-0.01, 0), at(0.31, 0));
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.vertices, (std::vector<VertexId>{0, 4, 5, 6, 7, 3}));
  EXPECT_EQ(r.stats.invalid_edges, 1);
  EXPECT_EQ(r.stats.candidates, 2);
  // The invalid edge bumps around its first invalid state (the scripted oracle
  // says: its middle), so vertices 1 and 2 are bumped alike.
  EXPECT_EQ(r.stats.bumps, 1);
  EXPECT_GT(costs.vertex.at(1), 0.0);
  EXPECT_NEAR(costs.vertex.at(1), costs.vertex.at(2), 1e-12);
}

TEST(LazyPlanner, AvoidsAnInvalidVertexAndBumpsAroundIt) {
  const Graph g = ladder();
  LearnedCosts costs = LearnedCosts::zeros(g);
  ScriptedOracle o;
  o.bad_states.insert({200, 0});  // vertex 2
  LazyPlannerParams p = params();
  p.unbump_on_success = false;  // see the bump alone
  const LazyPlanner planner(p);
  const auto r = planner.plan(g, costs, o, at(-0.01, 0), at(0.31, 0));
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.vertices, (std::vector<VertexId>{0, 4, 5, 6, 7, 3}));
  EXPECT_EQ(r.stats.invalid_vertices, 1);
  // c_b(x, y) = q / (1 + (d(x, y) / r)^2) on every vertex x, y = vertex 2.
  for (VertexId x = 0; x < g.vertexCount(); ++x) {
    const double d = g.metric()(g.vertex(x), g.vertex(2)) / *p.bump_radius;
    EXPECT_NEAR(costs.vertex.at(x), *p.bump_height / (1 + d * d), 1e-12) << x;
  }
  EXPECT_NEAR(costs.vertex.at(2), *p.bump_height, 1e-12);
}

TEST(LazyPlanner, FlagsResetAfterTheQueryCostsDoNot) {
  const Graph g = ladder();
  LearnedCosts costs = LearnedCosts::zeros(g);
  ScriptedOracle blocked;
  blocked.bad_states.insert({200, 0});
  LazyPlannerParams p = params();
  p.unbump_on_success = false;
  p.bump_height = 0.01;  // small: learned costs alone should not change the route
  const LazyPlanner planner(p);
  ASSERT_TRUE(planner.plan(g, costs, blocked, at(-0.01, 0), at(0.31, 0)).solved());
  // The obstacle is gone: the next query checks vertex 2 afresh and uses it again.
  ScriptedOracle clear;
  const auto r = planner.plan(g, costs, clear, at(-0.01, 0), at(0.31, 0));
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.vertices, (std::vector<VertexId>{0, 1, 2, 3}));
  EXPECT_GT(costs.vertex.at(2), 0.0);  // but what was learned persists
}

TEST(LazyPlanner, LearnedCostsSteerLaterQueries) {
  const Graph g = ladder();
  LearnedCosts costs = LearnedCosts::zeros(g);
  LazyPlannerParams p = params();
  p.unbump_on_success = false;
  p.bump_height = 1.0;  // heavy: the region around vertex 2 becomes expensive
  const LazyPlanner planner(p);
  ScriptedOracle blocked;
  blocked.bad_states.insert({200, 0});
  ASSERT_TRUE(planner.plan(g, costs, blocked, at(-0.01, 0), at(0.31, 0)).solved());
  ScriptedOracle clear;
  const auto r = planner.plan(g, costs, clear, at(-0.01, 0), at(0.31, 0));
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
  LearnedCosts costs = LearnedCosts::zeros(g);
  ScriptedOracle blocked;
  blocked.bad_motions.insert({{0, 0}, {100, 0}});
  LazyPlannerParams p = params();
  p.bump_height = 0.5;
  p.bump_radius = 0.02;
  const LazyPlanner planner(p);
  const auto first = planner.plan(g, costs, blocked, at(-0.01, 0), at(0.11, 0));
  ASSERT_TRUE(first.solved());
  EXPECT_EQ(first.stats.candidates, 2);
  // Bumped by q = 0.5 at its first invalid state (the scripted oracle says: its
  // middle m = (0.05, 0)); then the detour's success unbumps around a, c, d, b with
  // r_u = 0.01, every edge alike: d(m, a) = d(m, b) = 0.05 -> q / 26 each,
  // d(m, c) = d(m, d) = hypot(0.05, 0.1) -> q / 126 each.
  EXPECT_NEAR(costs.edge.at(0), 0.5 - 2 * 0.5 / 26 - 2 * 0.5 / 126, 1e-12);
  // Edge a-c (midpoint (0, 0.05)): bumped 0.5 / (1 + 12.5) = 0.037 (d = 0.0707,
  // r = 0.02), unbumped 2 q / 26 + 2 q / 126 = 0.046 (a, c at 0.05; b, d at 0.112):
  // floored at 0.
  EXPECT_EQ(costs.edge.at(1), 0.0);
  const auto second = planner.plan(g, costs, blocked, at(-0.01, 0), at(0.11, 0));
  ASSERT_TRUE(second.solved());
  EXPECT_EQ(second.stats.candidates, 1);  // learned: straight round the detour
  EXPECT_EQ(second.vertices, (std::vector<VertexId>{a, c, d, b}));
}

// The graph is only read: two queries on one roadmap, each with its own costs,
// do not see each other's learning (what lets threads share a roadmap).
TEST(LazyPlanner, QueriesWithTheirOwnCostsShareOneRoadmap) {
  const Graph g = ladder();
  LazyPlannerParams p = params();
  p.unbump_on_success = false;
  p.bump_height = 1.0;
  const LazyPlanner planner(p);
  LearnedCosts learner = LearnedCosts::zeros(g), fresh = LearnedCosts::zeros(g);
  ScriptedOracle blocked, clear;
  blocked.bad_states.insert({200, 0});
  ASSERT_TRUE(planner.plan(g, learner, blocked, at(-0.01, 0), at(0.31, 0)).solved());
  EXPECT_EQ(fresh.vertex, std::vector<double>(8, 0.0));
  EXPECT_EQ(planner.plan(g, fresh, clear, at(-0.01, 0), at(0.31, 0)).vertices, (std::vector<VertexId>{0, 1, 2, 3}));
  EXPECT_EQ(planner.plan(g, learner, clear, at(-0.01, 0), at(0.31, 0)).vertices,
            (std::vector<VertexId>{0, 4, 5, 6, 7, 3}));
  LearnedCosts wrong;  // sized for another roadmap
  EXPECT_THROW(planner.plan(g, wrong, clear, at(-0.01, 0), at(0.31, 0)), std::logic_error);
}

TEST(LazyPlanner, UnbumpLowersCostsButNeverBelowZero) {
  const Graph g = ladder();
  LearnedCosts costs = LearnedCosts::zeros(g);
  LazyPlannerParams p = params();
  const LazyPlanner planner(p);
  planner.bump(g, costs, g.vertex(1), +1.0);
  const double before = costs.vertex.at(1);
  planner.bump(g, costs, g.vertex(2), -1.0);
  EXPECT_LT(costs.vertex.at(1), before);
  planner.bump(g, costs, g.vertex(1), -1.0);
  planner.bump(g, costs, g.vertex(1), -1.0);
  for (VertexId x = 0; x < g.vertexCount(); ++x) EXPECT_GE(costs.vertex.at(x), 0.0);
  for (double e : costs.edge) EXPECT_GE(e, 0.0);
  EXPECT_EQ(costs.vertex.at(1), 0.0);
  // A successful query unbumps around its path's vertices.
  planner.bump(g, costs, g.vertex(2), +1.0);
  const double bumped = costs.vertex.at(2);
  ScriptedOracle clear;
  ASSERT_TRUE(planner.plan(g, costs, clear, at(-0.01, 0), at(0.31, 0)).solved());
  EXPECT_LT(costs.vertex.at(2), bumped);
}

// One rule for vertices and edges (docs/learning.md): an unbump at y lowers every
// edge near y, not only the edges of the path through it; and each call counts
// its source. Ladder, q = 0.2: bump at vertex 2 with r = 0.05, unbump at vertex 1
// with r_u = 0.01.
TEST(LazyPlanner, AnUnbumpLowersEveryEdgeNearItAndEventsAreCounted) {
  const Graph g = ladder();
  LearnedCosts costs = LearnedCosts::zeros(g);
  const LazyPlanner planner(params());
  planner.bump(g, costs, g.vertex(2), +1.0, roadmap::CostSource::kDeadEnd);
  // Edge 0-4 (midpoint (0, 0.05)) is d = hypot(0.2, 0.05) from vertex 2:
  // q / (1 + 0.0425 / 0.0025) = 0.2 / 18.
  EXPECT_NEAR(costs.edge.at(6), 0.2 / 18, 1e-12);
  const double e01 = costs.edge.at(0);  // edge 0-1, midpoint (0.05, 0), 0.15 from vertex 2
  EXPECT_NEAR(e01, 0.2 / 10, 1e-12);
  // Unbump at vertex 1 (0.05 from the midpoints of 0-1 and 1-2): each of those
  // edges loses q / (1 + 25), whichever path went through vertex 1.
  planner.bump(g, costs, g.vertex(1), -1.0, roadmap::CostSource::kPlan);
  EXPECT_NEAR(costs.edge.at(0), e01 - 0.2 / 26, 1e-12);
  planner.bump(g, costs, g.vertex(2), -1.0, roadmap::CostSource::kLazyValid);
  planner.bump(g, costs, g.vertex(2), +1.0, roadmap::CostSource::kLazyInvalid);
  planner.bump(g, costs, g.vertex(2), +1.0);  // untracked: counts nowhere
  EXPECT_EQ(costs.events, (roadmap::CostEvents{1, 1, 1, 1}));
  // A query counts its own: one invalid vertex (a bump), then a valid candidate of
  // six vertices (six unbumps).
  ScriptedOracle o;
  o.bad_states.insert({200, 0});
  LearnedCosts fresh = LearnedCosts::zeros(g);
  ASSERT_TRUE(planner.plan(g, fresh, o, at(-0.01, 0), at(0.31, 0)).solved());
  EXPECT_EQ(fresh.events, (roadmap::CostEvents{1, 6, 0, 0}));
}

TEST(LazyPlanner, ReportsUnreachableGoalAndUnconnectedStart) {
  const Graph g = ladder();
  LearnedCosts costs = LearnedCosts::zeros(g);
  ScriptedOracle o;
  o.bad_states.insert({300, 0});  // the goal's only neighbour
  EXPECT_EQ(LazyPlanner(params()).plan(g, costs, o, at(-0.01, 0), at(0.31, 0)).status, ObjectPlanStatus::kNoPath);
  EXPECT_EQ(LazyPlanner(params()).plan(g, costs, o, at(-0.5, 0), at(0.31, 0)).status,
            ObjectPlanStatus::kStartNotConnected);
  EXPECT_EQ(LazyPlanner(params()).plan(g, costs, o, at(-0.01, 0), at(0.9, 0)).status,
            ObjectPlanStatus::kGoalNotConnected);
}

// Two routes between the same endpoints, through distinct vertices: A* must weigh
// w(a, b) = length + cost_weight * ((c(a) + c(b)) / 2 + edge cost) exactly. The
// direct route a-m-b (0.1 long) runs through m; the detour a-n-b through n is
// 2 * hypot(0.05, 0.05) = 0.141421 long. With c(m) alone non-zero, and a, b free,
// the direct route weighs 0.1 + w * c(m) (m is the end of two edges, half each).
TEST(LazyPlanner, EdgeWeightsCombineLengthAndMeanVertexCost) {
  Graph g(Metric(0.01));
  const auto a = g.addVertex(at(0, 0)), m = g.addVertex(at(0.05, 0)), b = g.addVertex(at(0.1, 0));
  const auto n = g.addVertex(at(0.05, 0.05));
  g.addEdge(a, m);
  g.addEdge(m, b);
  g.addEdge(a, n);
  g.addEdge(n, b);
  LazyPlannerParams p = params();
  p.unbump_on_success = false;
  ScriptedOracle o;
  const std::vector<VertexId> direct{a, m, b}, detour{a, n, b};
  auto route = [&](double cm, double weight) {
    LearnedCosts costs = LearnedCosts::zeros(g);
    costs.vertex[m] = cm;
    p.cost_weight = weight;
    return LazyPlanner(p).plan(g, costs, o, at(0, 0), at(0.1, 0)).vertices;
  };
  EXPECT_EQ(route(0.04, 1.0), direct);    // 0.1 + 0.04 = 0.14 < 0.1414
  EXPECT_EQ(route(0.045, 1.0), detour);   // 0.1 + 0.045 = 0.145 > 0.1414
  EXPECT_EQ(route(0.02, 2.0), direct);    // 0.1 + 2 * 0.02 = 0.14
  EXPECT_EQ(route(0.0225, 2.0), detour);  // 0.1 + 2 * 0.0225 = 0.145
  EXPECT_EQ(route(1.0, 0.0), direct);     // costs weigh nothing: the shorter route
  EXPECT_THROW(LazyPlanner(LazyPlannerParams{.connect_k = 0}), std::exception);
}

// A bump on a vertex of the shorter of two routes sends the search round the
// longer one -- through the vertex costs alone (edge costs weigh nothing here).
//   short route s - u - t: 2 * hypot(0.2, 0.05) = 0.412311
//   long route  s - l - t: 2 * hypot(0.2, 0.15) = 0.5
// Bump at u, q, r = 0.05, vertices only: c(u) = q, c(s) = c(t) = q / (1 + 17)
// (d(s, u)^2 / r^2 = 0.0425 / 0.0025 = 17), c(l) = q / (1 + 16) (d(u, l) = 0.2).
//   q = 0.3:  short 0.412311 + (c(s) + 2 c(u) + c(t)) / 2 = 0.412311 + 0.316667 = 0.728978
//             long  0.5 + (c(s) + 2 c(l) + c(t)) / 2   = 0.5 + 0.034314       = 0.534314 -> long
//   q = 0.05: short 0.412311 + 0.052778 = 0.465089; long 0.5 + 0.005719 = 0.505719 -> short
TEST(LazyPlanner, VertexCostsSteerTheSearch) {
  Graph g(Metric(0.01));
  const auto s = g.addVertex(at(0, 0)), t = g.addVertex(at(0.4, 0));
  const auto u = g.addVertex(at(0.2, 0.05)), l = g.addVertex(at(0.2, -0.15));
  g.addEdge(s, u);
  g.addEdge(u, t);
  g.addEdge(s, l);
  g.addEdge(l, t);
  ScriptedOracle o;
  auto route = [&](double q) {
    LazyPlannerParams p = params();
    p.unbump_on_success = false;
    p.bump_height = q;
    p.edge_cost_weight = 0;
    const LazyPlanner planner(p);
    LearnedCosts costs = LearnedCosts::zeros(g);
    planner.bump(g, costs, g.vertex(u), +1.0);
    EXPECT_NEAR(costs.vertex[s], q / 18, 1e-12);
    EXPECT_NEAR(costs.vertex[l], q / 17, 1e-12);
    const auto r = planner.plan(g, costs, o, at(0, 0), at(0.4, 0));
    EXPECT_TRUE(r.solved());
    return r.vertices;
  };
  EXPECT_EQ(route(0.0), (std::vector<VertexId>{s, u, t}));   // nothing learned: the shorter route
  EXPECT_EQ(route(0.05), (std::vector<VertexId>{s, u, t}));  // a small bump does not outweigh 0.0877 of length
  EXPECT_EQ(route(0.3), (std::vector<VertexId>{s, l, t}));   // a large one does
}

/// A scripted oracle whose invalid motions first become invalid at a fraction t.
class FractionOracle : public ScriptedOracle {
 public:
  double t = 0.25;
  double firstInvalidFraction(const Configuration&, const Configuration&) const override { return t; }
};

// An invalid edge A -> B bumps around interpolate(A, B, t), t its first invalid
// fraction: with A = (0, 0), B = (0.4, 0), t = 0.25 that is y = (0.1, 0). Two
// probe vertices off every route, P = (0.1, 0.02) and Q = (0.3, 0.02), mirror
// images about the edge's middle: P is the one bumped most.
TEST(LazyPlanner, BumpOnAnInvalidEdgeLandsAtItsFirstInvalidState) {
  Graph g(Metric(0.01));
  const auto A = g.addVertex(at(0, 0)), B = g.addVertex(at(0.4, 0));
  const auto c = g.addVertex(at(0, 0.1)), d = g.addVertex(at(0.4, 0.1));
  const auto P = g.addVertex(at(0.1, 0.02)), Q = g.addVertex(at(0.3, 0.02));
  g.addEdge(A, B);  // edge 0: direct, blocked
  g.addEdge(A, c);
  g.addEdge(c, d);
  g.addEdge(d, B);
  FractionOracle o;
  o.bad_motions.insert({{0, 0}, {400, 0}});
  LazyPlannerParams p = params();
  p.unbump_on_success = false;
  const LazyPlanner planner(p);
  LearnedCosts costs = LearnedCosts::zeros(g);
  const auto r = planner.plan(g, costs, o, at(0, 0), at(0.4, 0));
  ASSERT_TRUE(r.solved());
  ASSERT_EQ(r.stats.bumps, 1);
  // c_b(x, y) = q / (1 + (d(x, y) / r)^2) with y = (0.1, 0), positions by hand.
  const std::vector<std::pair<VertexId, double>> dist{
      {A, 0.1}, {B, 0.3}, {c, std::hypot(0.1, 0.1)}, {d, std::hypot(0.3, 0.1)}, {P, 0.02}, {Q, std::hypot(0.2, 0.02)}};
  for (const auto& [x, dx] : dist) {
    const double k = dx / *p.bump_radius;
    EXPECT_NEAR(costs.vertex[x], *p.bump_height / (1 + k * k), 1e-12) << x;
  }
  EXPECT_GT(costs.vertex[P], 2 * costs.vertex[Q]);
  EXPECT_EQ(std::max_element(costs.vertex.begin(), costs.vertex.end()) - costs.vertex.begin(), P);
  // The edge itself is bumped at its midpoint (0.2, 0), 0.1 from y.
  EXPECT_NEAR(costs.edge[0], *p.bump_height / (1 + 4.0), 1e-12);
}

}  // namespace
}  // namespace regrip::object_planning
