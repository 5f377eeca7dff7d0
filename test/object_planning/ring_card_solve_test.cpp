// Every bundled problem is solved from a roadmap grown in the test from the
// shipped operator queries, and the returned path passes an independent check:
// every state at the scene's resolution, one by one.
#include <gtest/gtest.h>

#include "regrip/core/interpolation.hpp"
#include "regrip/object_planning/lazy_planner.hpp"
#include "regrip/object_planning/object_query.hpp"
#include "regrip/roadmap/grow_session.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"
#include "regrip/scene/keyframes.hpp"
#include "regrip/scene/ring_card.hpp"

namespace regrip::object_planning {
namespace {

/// Independent of CollisionWorld::isMotionValid's bisection: discretize, check each.
bool everyStateValid(const collision::CollisionWorld& w, const std::vector<Configuration>& path) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    for (const auto& X : discretize(w.metric(), path[i], path[i + 1], w.resolution()))
      if (!w.isValid(X)) return false;
  return !path.empty();
}

class RingCardSolve : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    puzzle_ = new scene::Puzzle(scene::loadPuzzle(scene::bundledPuzzleDir()));
    const auto world = puzzle_->scene.world();
    graph_ = new roadmap::Graph(world.metric());
    roadmap::seedOmpl(1);
    roadmap::growRoadmap(world, roadmap::GrowParams{}, *graph_, shippedQueries());
  }
  static roadmap::GrowQueries shippedQueries() {
    roadmap::GrowQueries q;
    q.file = (scene::bundledPuzzleDir() / "queries.yaml").string();
    q.chains = scene::loadQueries(q.file);
    return q;
  }
  static void TearDownTestSuite() {
    delete graph_;
    delete puzzle_;
  }
  static scene::Puzzle* puzzle_;
  static roadmap::Graph* graph_;
};
scene::Puzzle* RingCardSolve::puzzle_ = nullptr;
roadmap::Graph* RingCardSolve::graph_ = nullptr;

TEST_F(RingCardSolve, ShippedQueriesMatchTheGeneratedChains) {
  const auto shipped = scene::loadQueries(scene::bundledPuzzleDir() / "queries.yaml");
  const auto generated = scene::ringCardChains(*puzzle_);
  ASSERT_EQ(shipped.size(), generated.size());
  const Metric& m = graph_->metric();
  for (std::size_t c = 0; c < shipped.size(); ++c) {
    ASSERT_EQ(shipped[c].frames.size(), generated[c].frames.size()) << shipped[c].name;
    for (std::size_t k = 0; k < shipped[c].frames.size(); ++k)
      EXPECT_LT(m(shipped[c].frames[k], generated[c].frames[k]), 1e-7) << shipped[c].name << " " << k;
  }
}

TEST_F(RingCardSolve, RoadmapEdgesAreValidAgainstTheFixedObject) {
  EXPECT_EQ(graph_->componentCount(), 1);  // every hooked state reaches every other
  const auto world = puzzle_->scene.world();
  for (const auto& e : graph_->edges()) EXPECT_TRUE(world.isMotionValid(graph_->vertex(e.a), graph_->vertex(e.b)));
}

TEST_F(RingCardSolve, EveryBundledProblemIsSolvedAndThePathChecksOut) {
  for (const auto& p : puzzle_->problems.problems) {
    roadmap::LearnedCosts costs = roadmap::LearnedCosts::zeros(*graph_);  // fresh costs for each problem
    const auto world = puzzle_->worldFor(p);
    const WorldOracle oracle(world);
    const auto plan = LazyPlanner().plan(*graph_, costs, oracle, p.start, p.goal);
    ASSERT_TRUE(plan.solved()) << p.name << ": " << toString(plan.status);
    EXPECT_EQ(world.metric()(plan.path.front(), p.start), 0.0);
    EXPECT_EQ(world.metric()(plan.path.back(), p.goal), 0.0);
    EXPECT_TRUE(everyStateValid(world, plan.path)) << p.name;
    const auto shorter = shortcutPath(world, plan.path);
    EXPECT_LE(pathLength(world.metric(), shorter), plan.length + 1e-12) << p.name;
    EXPECT_TRUE(everyStateValid(world, shorter)) << p.name;
  }
}

TEST_F(RingCardSolve, TheObstacleProblemFindsTheObstacleLazily) {
  auto costs = roadmap::LearnedCosts::zeros(*graph_);
  const auto& p = puzzle_->problems.get("change_obstacle");
  const auto world = puzzle_->worldFor(p);
  const auto plan = LazyPlanner().plan(*graph_, costs, WorldOracle(world), p.start, p.goal);
  ASSERT_TRUE(plan.solved());
  EXPECT_GE(plan.stats.candidates, 2);  // the first candidate goes over the card, into the block
  EXPECT_GE(plan.stats.invalid_edges + plan.stats.invalid_vertices, 1);
  // And without the block the plain change is shorter.
  auto fresh = roadmap::LearnedCosts::zeros(*graph_);
  const auto& c = puzzle_->problems.get("change");
  const auto plain = LazyPlanner().plan(*graph_, fresh, WorldOracle(puzzle_->worldFor(c)), c.start, c.goal);
  EXPECT_LT(plain.length, plan.length);
}

// Paper Table II at the object level: nine runs of `change` with costs kept, the
// block of `change_obstacle` present in runs 3-6. Checked as in the query: roadmap
// edges against the obstacles alone, the query's own edges against everything.
// Returns each run's candidate count and roadmap vertices.
struct Run {
  int candidates;
  std::vector<roadmap::VertexId> vertices;
};
std::vector<Run> tableTwo(const scene::Puzzle& pz, const roadmap::Graph& g, const LazyPlannerParams& p) {
  const LazyPlanner planner(p);
  auto costs = roadmap::LearnedCosts::zeros(g);
  std::vector<Run> runs;
  for (int i = 1; i <= 9; ++i) {
    const auto& prob = pz.problems.get(i >= 3 && i <= 6 ? "change_obstacle" : "change");
    const ProblemWorlds w(pz, prob);
    const auto r = planner.plan(g, costs, WorldOracle(w.obstacles), WorldOracle(w.full), prob.start, prob.goal);
    EXPECT_TRUE(r.solved()) << "run " << i;
    runs.push_back({r.stats.candidates, r.vertices});
  }
  return runs;
}

// The pattern of the paper's Table II (IV-B), with the default learning: runs 1
// and 2 give the same path; run 3 meets the block and tries several candidates;
// runs 4-6 need fewer (they learned where the block is); runs 7-9, the block
// gone, keep the detour (its cost must first come down through other queries).
TEST_F(RingCardSolve, LearningAcrossRunsFollowsTableII) {
  const auto runs = tableTwo(*puzzle_, *graph_, LazyPlannerParams{});
  ASSERT_EQ(runs.size(), 9u);
  EXPECT_EQ(runs[0].vertices, runs[1].vertices);
  EXPECT_GE(runs[2].candidates, 2);
  EXPECT_NE(runs[2].vertices, runs[0].vertices);  // the block is on the first path
  for (int i = 3; i < 6; ++i) EXPECT_LT(runs[i].candidates, runs[2].candidates) << "run " << i + 1;
  for (int i = 6; i < 9; ++i) {
    EXPECT_EQ(runs[i].vertices, runs[5].vertices) << "run " << i + 1;
    EXPECT_EQ(runs[i].candidates, 1) << "run " << i + 1;
  }
}

// The vertex costs on their own (edge costs weigh nothing): the block stops two
// short routes from vertex 1 to vertex 4 -- the straight edge 1-4, which has no
// vertex of its own and shares both ends with the detour, and the route through
// vertices 2 and 3 (its first invalid state 0.016 from vertex 2). Vertex costs can
// learn the second one only, so runs 4-6 try one candidate fewer than run 3; with
// no learned cost in the weight at all, every run with the block tries as many as
// run 3 (flags reset after each query).
TEST_F(RingCardSolve, VertexCostsAloneLearnTheRouteThatHasVerticesOfItsOwn) {
  LazyPlannerParams p;
  p.edge_cost_weight = 0;
  const auto runs = tableTwo(*puzzle_, *graph_, p);
  ASSERT_EQ(runs.size(), 9u);
  for (int i = 3; i < 6; ++i) EXPECT_EQ(runs[i].candidates, runs[2].candidates - 1) << "run " << i + 1;
  p.cost_weight = 0;
  const auto blind = tableTwo(*puzzle_, *graph_, p);
  for (int i = 3; i < 6; ++i) EXPECT_EQ(blind[i].candidates, blind[2].candidates) << "run " << i + 1;
}

TEST_F(RingCardSolve, GrowingIsDeterministic) {
  const auto world = puzzle_->scene.world();
  roadmap::Graph again(world.metric());
  roadmap::growRoadmap(world, roadmap::GrowParams{}, again, shippedQueries());
  ASSERT_EQ(again.vertexCount(), graph_->vertexCount());
  ASSERT_EQ(again.edgeCount(), graph_->edgeCount());
  for (int v = 0; v < again.vertexCount(); ++v) EXPECT_EQ(again.vertex(v).p, graph_->vertex(v).p);
}

}  // namespace
}  // namespace regrip::object_planning
