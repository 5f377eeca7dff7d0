// Algorithm 1's rules on small hand-made roadmaps in an empty world.
#include "regrip/roadmap/grow.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "regrip/geometry/shapes.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"
#include "regrip/roadmap/search.hpp"

namespace regrip::roadmap {
namespace {

Configuration at(double x, double y) { return {{x, y, 0}, Eigen::Quaterniond::Identity()}; }

class Grow : public ::testing::Test {
 protected:
  Grow() : world_(Metric(0.01), 0.001), graph_(Metric(0.01)) {
    world_.setMovable("dot", geometry::Shape::box({0.001, 0.001, 0.001}));
    world_.setWorkspace(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
    params_.radius = 0.1;
    params_.cycle_factor = 2.0;
  }
  collision::CollisionWorld world_;
  Graph graph_;
  GrowParams params_;
};

TEST_F(Grow, QueryJoiningTwoComponentsIsAdded) {
  graph_.addVertex(at(0, 0));
  graph_.addVertex(at(0.15, 0));  // out of reach of the first: two components
  ASSERT_EQ(graph_.componentCount(), 2);
  RoadmapGrower g(world_, params_);
  const auto r = g.grow(graph_, at(0.05, 0.01), at(0.1, 0.01));
  EXPECT_TRUE(r.endpoints_added);
  EXPECT_TRUE(r.connected);
  EXPECT_EQ(graph_.vertexCount(), 4);
  EXPECT_EQ(graph_.componentCount(), 1);
}

TEST_F(Grow, QueryInEmptySpaceIsAdded) {
  RoadmapGrower g(world_, params_);
  const auto r = g.grow(graph_, at(0, 0), at(0.5, 0));  // no near vertices at all
  EXPECT_TRUE(r.endpoints_added);
  EXPECT_EQ(r.how, "straight edge");
  EXPECT_EQ(graph_.vertexCount(), 2);
  EXPECT_EQ(graph_.edgeCount(), 1);
}

TEST_F(Grow, RedundantQueryAddsNothing) {
  const auto a = graph_.addVertex(at(0, 0)), b = graph_.addVertex(at(0.08, 0));
  graph_.addEdge(a, b);
  RoadmapGrower g(world_, params_);
  const auto r = g.grow(graph_, at(0.01, 0.01), at(0.07, 0.01));
  EXPECT_FALSE(r.endpoints_added);
  EXPECT_EQ(r.how, "already connected");
  EXPECT_EQ(graph_.vertexCount(), 2);
  EXPECT_EQ(graph_.edgeCount(), 1);
}

TEST_F(Grow, UsefulCycleQueryIsAdded) {
  // v1 and v2 are 6 cm apart, but the roadmap joins them only by a detour of
  // about 0.56 m: a configuration between them closes a useful cycle.
  const auto v1 = graph_.addVertex(at(0, 0)), v2 = graph_.addVertex(at(0.06, 0));
  const auto u1 = graph_.addVertex(at(0, 0.25)), u2 = graph_.addVertex(at(0.06, 0.25));
  graph_.addEdge(v1, u1);
  graph_.addEdge(u1, u2);
  graph_.addEdge(u2, v2);
  RoadmapGrower g(world_, params_);
  EXPECT_TRUE(g.usefulCycle(graph_, at(0.03, 0.0)));
  const auto r = g.grow(graph_, at(0.03, 0.0), at(0.03, 0.005));
  EXPECT_TRUE(r.endpoints_added);
  // The new vertex joins v1 and v2 directly: the detour is no longer needed.
  EXPECT_TRUE(graph_.findEdge(4, v1).has_value());
  EXPECT_TRUE(graph_.findEdge(4, v2).has_value());

  // With a short enough detour, the same place is not a useful cycle.
  Graph short_(Metric(0.01));
  const auto a = short_.addVertex(at(0, 0)), b = short_.addVertex(at(0.06, 0)), c = short_.addVertex(at(0.03, 0.01));
  short_.addEdge(a, c);
  short_.addEdge(c, b);
  EXPECT_FALSE(g.usefulCycle(short_, at(0.03, 0.0)));
}

TEST_F(Grow, PlannerPathIsAddedSparselyAroundAWall) {
  // A wall between start and goal: OMPL finds a way round; only a few of its
  // states become vertices.
  world_.addFixed("wall", geometry::Shape::box({0.01, 0.2, 0.2}), at(0.05, 0));
  params_.planner_check_budget = 200000;
  RoadmapGrower g(world_, params_);
  const auto r = g.grow(graph_, at(0, 0), at(0.1, 0));
  ASSERT_TRUE(r.connected) << r.how;
  EXPECT_EQ(r.how, "planner");
  EXPECT_EQ(graph_.componentCount(), 1);
  EXPECT_LE(graph_.vertexCount(), 8);  // sparse: a handful, not the planner's every state
  for (const auto& e : graph_.edges()) EXPECT_TRUE(world_.isMotionValid(graph_.vertex(e.a), graph_.vertex(e.b)));
}

TEST_F(Grow, InvalidEndpointIsRefused) {
  world_.addFixed("wall", geometry::Shape::box({0.01, 0.2, 0.2}), at(0.05, 0));
  RoadmapGrower g(world_, params_);
  EXPECT_EQ(g.grow(graph_, at(0.05, 0), at(0.1, 0)).how, "invalid endpoint");
  EXPECT_EQ(graph_.vertexCount(), 0);
}

// The useful-cycle rule applied to the query itself (roadmap/grow.hpp): q_start
// and q_goal, 0.2 apart, are each near one vertex only (v1, v2; radius 0.1), so
// neither the visibility rule (one component) nor ULoop (two near vertices
// needed) adds them. The roadmap joins v1 and v2 by a detour of
// 0.49 + 0.2 + 0.49 = 1.18 > K * 0.2 = 0.4, and the straight motion is valid:
// the query's endpoints and their edge are added. With a direct v1-v2 edge the
// roadmap's way is 0.01 + 0.2 + 0.01 = 0.22 <= 0.4: nothing is added.
TEST_F(Grow, QueryThatShortensADetourAddsItsEdge) {
  const auto v1 = graph_.addVertex(at(0, 0.01)), v2 = graph_.addVertex(at(0.2, 0.01));
  const auto u1 = graph_.addVertex(at(0, 0.5)), u2 = graph_.addVertex(at(0.2, 0.5));
  graph_.addEdge(v1, u1);
  graph_.addEdge(u1, u2);
  graph_.addEdge(u2, v2);
  Graph direct = graph_;
  direct.addEdge(v1, v2);
  RoadmapGrower g(world_, params_);
  ASSERT_FALSE(g.usefulCycle(graph_, at(0, 0)));
  ASSERT_FALSE(g.usefulCycle(graph_, at(0.2, 0)));
  const auto r = g.grow(graph_, at(0, 0), at(0.2, 0));
  EXPECT_EQ(r.how, "useful cycle");
  EXPECT_FALSE(r.endpoints_added);  // not by step 2: by the query-level rule
  EXPECT_TRUE(r.connected);
  ASSERT_EQ(graph_.vertexCount(), 6);
  EXPECT_TRUE(graph_.findEdge(4, 5).has_value());  // q_start - q_goal
  EXPECT_TRUE(graph_.findEdge(4, v1).has_value());
  EXPECT_TRUE(graph_.findEdge(5, v2).has_value());

  const auto again = g.grow(direct, at(0, 0), at(0.2, 0));
  EXPECT_EQ(again.how, "already connected");
  EXPECT_EQ(direct.vertexCount(), 4);
  EXPECT_EQ(direct.edgeCount(), 4);
}

TEST(Graph, NearestAndComponents) {
  Graph g(Metric(1.0));
  for (int i = 0; i < 10; ++i) g.addVertex(at(0.1 * i, 0));
  g.addEdge(0, 1);
  g.addEdge(2, 3);
  EXPECT_EQ(g.componentCount(), 8);
  EXPECT_EQ(g.nearestK(at(0.31, 0), 2), (std::vector<VertexId>{3, 4}));
  EXPECT_EQ(g.near(at(0.0, 0), 0.15), (std::vector<VertexId>{0, 1}));
  EXPECT_EQ(g.addEdge(1, 0), 0);  // an existing edge is not added twice
  EXPECT_THROW(g.addEdge(2, 2), std::logic_error);
}

}  // namespace
}  // namespace regrip::roadmap

namespace regrip::roadmap {
namespace {

// A problem's world (RoadmapGrower::grow, `problem_world`): the scene's world with
// the problem's obstacles. A query the roadmap joins only through an obstacle is
// not joined in that world; growing it there adds a route that avoids it.
TEST(GrowInProblemWorld, AnObstacleOnTheOnlyRouteMakesTheQueryGrowAnotherOne) {
  collision::CollisionWorld scene(Metric(0.01), 0.001);
  scene.setMovable("dot", geometry::Shape::box({0.001, 0.001, 0.001}));
  scene.setWorkspace(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
  collision::CollisionWorld problem = scene;
  problem.addFixed("block", geometry::Shape::box({0.02, 0.02, 0.02}), at(0.25, 0), true);  // on the straight line
  GrowParams params;
  params.radius = 0.1;
  Graph graph(Metric(0.01));
  RoadmapGrower g(scene, params);
  const Configuration s = at(0, 0), t = at(0.5, 0);
  ASSERT_EQ(g.grow(graph, s, t).how, "straight edge");  // in the scene alone
  ASSERT_EQ(graph.edgeCount(), 1);
  seedOmpl(1);
  const auto r = g.grow(graph, s, t, nullptr, &problem);
  EXPECT_NE(r.how, "already connected");
  ASSERT_TRUE(r.connected) << r.how;
  EXPECT_GT(r.vertices_added, 0);
  // A roadmap path from s to t whose every vertex and edge is valid in the
  // problem's world: the straight edge is blocked, so it is another route.
  const VertexId vs = graph.near(s, 1e-12).at(0), vt = graph.near(t, 1e-12).at(0);
  const SearchGraph sg{graph, {}, {}};
  const auto path = astar(
      sg, vs, vt,
      [&](int, VertexId a, VertexId b, double len) {
        return problem.isMotionValid(graph.vertex(a), graph.vertex(b)) ? len : std::numeric_limits<double>::infinity();
      },
      [&](VertexId v) { return problem.isValid(graph.vertex(v)); });
  ASSERT_TRUE(path.found);
  EXPECT_GT(path.vertices.size(), 2u);
  // Asked again in the problem's world, the roadmap now answers it.
  EXPECT_EQ(g.grow(graph, s, t, nullptr, &problem).how, "already connected");
}

}  // namespace
}  // namespace regrip::roadmap
