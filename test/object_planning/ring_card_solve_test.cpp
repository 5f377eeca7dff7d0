// Every bundled problem is solved from a roadmap grown in the test from the
// shipped operator queries, and the returned path passes an independent check:
// every state at the scene's resolution, one by one.
#include <gtest/gtest.h>

#include "regrip/core/interpolation.hpp"
#include "regrip/object_planning/lazy_planner.hpp"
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
