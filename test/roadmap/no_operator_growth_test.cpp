// Growth without an operator on the bundled ring-and-card puzzle (docs/roadmap.md,
// "Growth without an operator"): from a problem's own start and goal, with the
// relaxation method behind RunPlanner, the roadmap joins the problem; the roadmap
// path checks out state by state in the real puzzle, and the same seed grows the
// same roadmap. CI-sized: one problem (flip), one round.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "regrip/core/interpolation.hpp"
#include "regrip/roadmap/grow_session.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"
#include "regrip/roadmap/search.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::roadmap {
namespace {

struct Grown {
  Graph graph;
  GrowSessionResult session;
};

Grown growFlip(const scene::Puzzle& pz, const collision::CollisionWorld& world, std::uint32_t seed) {
  const scene::Problem& p = pz.problems.get("flip");
  GrowQueries q;
  q.file = pz.problems.file.string();
  q.problems = {{p.name, p.start, p.goal, nullptr}};
  GrowParams params;
  params.narrow_passage = NarrowPassage::kRelaxation;
  params.planner_time_s = 600;  // the check budgets bound it, not the clock
  seedOmpl(seed);
  Grown g{Graph(world.metric()), {}};
  g.session = growRoadmap(world, params, g.graph, q);
  return g;
}

/// Two growths with seed 1, made once for the suite (each is several seconds).
class NoOperatorGrowth : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pz_ = new scene::Puzzle(scene::loadPuzzle(scene::bundledPuzzleDir()));
    world_ = new collision::CollisionWorld(pz_->scene.world());
    a_ = new Grown(growFlip(*pz_, *world_, 1));
    b_ = new Grown(growFlip(*pz_, *world_, 1));
  }
  static void TearDownTestSuite() {
    delete b_;
    delete a_;
    delete world_;
    delete pz_;
  }
  static inline scene::Puzzle* pz_ = nullptr;
  static inline collision::CollisionWorld* world_ = nullptr;
  static inline Grown *a_ = nullptr, *b_ = nullptr;
};

TEST_F(NoOperatorGrowth, FlipIsJoinedAndItsRoadmapPathIsValidStateByState) {
  const auto& world = *world_;
  const scene::Problem& p = pz_->problems.get("flip");
  ASSERT_FALSE(world.isMotionValid(p.start, p.goal));  // no straight way: the ring must leave the hole
  const Grown& g = *a_;
  ASSERT_EQ(g.session.joined, (std::vector<std::string>{"flip"}));
  // The roadmap path, by A* over the graph, walked at a quarter of the motion
  // resolution and checked state by state (not by isMotionValid's stepping).
  const auto s = g.graph.near(p.start, 1e-12), t = g.graph.near(p.goal, 1e-12);
  ASSERT_FALSE(s.empty());
  ASSERT_FALSE(t.empty());
  const SearchGraph sg{g.graph, {}, {}};
  const auto path = astar(
      sg, s[0], t[0], [](int, VertexId, VertexId, double len) { return len; }, [](VertexId) { return true; });
  ASSERT_TRUE(path.found);
  EXPECT_GT(path.vertices.size(), 2u);  // through the passage, not one straight edge
  const double step = world.resolution() / 4;
  for (std::size_t i = 0; i + 1 < path.vertices.size(); ++i) {
    const Configuration &a = g.graph.vertex(path.vertices[i]), &b = g.graph.vertex(path.vertices[i + 1]);
    const int n = std::max(1, int(std::ceil(world.metric()(a, b) / step)));
    for (int k = 0; k <= n; ++k) {
      const Configuration X = interpolate(a, b, double(k) / n);
      ASSERT_TRUE(world.isValid(X)) << "edge " << i << " step " << k << " of " << n << ": " << world.check(X).hit;
    }
  }
}

TEST_F(NoOperatorGrowth, TheSameSeedGrowsTheSameRoadmap) {
  const Grown &a = *a_, &b = *b_;
  ASSERT_EQ(a.graph.vertexCount(), b.graph.vertexCount());
  ASSERT_EQ(a.graph.edgeCount(), b.graph.edgeCount());
  for (int v = 0; v < a.graph.vertexCount(); ++v) {
    EXPECT_EQ(a.graph.vertex(v).p, b.graph.vertex(v).p);
    EXPECT_EQ(a.graph.vertex(v).q.coeffs(), b.graph.vertex(v).q.coeffs());
  }
  for (int e = 0; e < a.graph.edgeCount(); ++e) {
    EXPECT_EQ(a.graph.edge(e).a, b.graph.edge(e).a);
    EXPECT_EQ(a.graph.edge(e).b, b.graph.edge(e).b);
  }
}

}  // namespace
}  // namespace regrip::roadmap

namespace regrip::roadmap {
namespace {

// The second bundled puzzle, of another kind (docs/puzzle.md): the twisted bar
// screws through a window. Both problems join from nothing, and every roadmap edge
// between their starts and goals checks out state by state at the scene's motion
// resolution (5 mm, a third of the window's clearance). Discrete checking promises
// no more: paths pulled tight (compaction, Algorithm 1's sparse insertion) graze the
// window between those steps -- at half or a quarter of the step, and still at a
// 2 mm resolution -- as OMPL's planners' paths do on this puzzle (docs/puzzle.md).
TEST(NoOperatorGrowthTwistedBar, BothProblemsJoinAndTheirPathsAreValidStateByState) {
  const scene::Puzzle pz = scene::loadPuzzle(scene::bundledPuzzleDir("twisted_bar"));
  const auto world = pz.scene.world();
  GrowQueries q;
  q.file = pz.problems.file.string();
  for (const auto& p : pz.problems.problems) {
    ASSERT_FALSE(world.isMotionValid(p.start, p.goal)) << p.name;
    q.problems.push_back({p.name, p.start, p.goal, nullptr});
  }
  GrowParams params;
  params.narrow_passage = NarrowPassage::kRelaxation;
  params.planner_time_s = 600;
  seedOmpl(1);
  Graph graph(world.metric());
  const auto session = growRoadmap(world, params, graph, q);
  EXPECT_TRUE(session.unjoined.empty());
  const SearchGraph sg{graph, {}, {}};
  for (const auto& p : pz.problems.problems) {
    const auto path = astar(
        sg, graph.near(p.start, 1e-12).at(0), graph.near(p.goal, 1e-12).at(0),
        [](int, VertexId, VertexId, double len) { return len; }, [](VertexId) { return true; });
    ASSERT_TRUE(path.found) << p.name;
    for (std::size_t i = 0; i + 1 < path.vertices.size(); ++i) {
      const Configuration &a = graph.vertex(path.vertices[i]), &b = graph.vertex(path.vertices[i + 1]);
      const int n = std::max(1, int(std::ceil(world.metric()(a, b) / world.resolution())));
      for (int k = 0; k <= n; ++k)
        ASSERT_TRUE(world.isValid(interpolate(a, b, double(k) / n))) << p.name << " edge " << i << " step " << k;
    }
  }
}

}  // namespace
}  // namespace regrip::roadmap
