// Iterative relaxation (roadmap/relaxation.hpp) on a bar and a wall with a slot,
// built in code: the erosion depths from the bodies' thickness and L, the relaxed
// worlds' shapes, the local repair of a path that only the relaxed world allows,
// and a seeded plan whose path is valid in the real world state by state.
#include "regrip/roadmap/relaxation.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "regrip/core/error.hpp"
#include "regrip/core/interpolation.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"

namespace regrip::roadmap {
namespace {

Configuration at(double x, double z, double roll = 0) {
  return {{x, 0, z}, Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))};
}

/// Every state of the path at a quarter of the motion resolution is valid: a check
/// independent of CollisionWorld::isMotionValid's stepping.
void expectValidStateByState(const collision::CollisionWorld& w, const std::vector<Configuration>& path) {
  ASSERT_FALSE(path.empty());
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = std::max(1, int(std::ceil(w.metric()(path[i], path[i + 1]) / (w.resolution() / 4))));
    for (int k = 0; k <= n; ++k) {
      const Configuration X = interpolate(path[i], path[i + 1], double(k) / n);
      ASSERT_TRUE(w.isValid(X)) << "segment " << i << " step " << k << ": " << w.check(X).hit;
    }
  }
}

/// A wall 10 mm thick (normal x) with a 12 mm slot (|z| < 6 mm) and a bar
/// 4 x 80 x 10 mm: lying flat (its 80 mm along y) it passes the slot with 1 mm to
/// spare above and below; standing up (rolled 90 degrees about x) it cannot.
class Relaxation : public ::testing::Test {
 protected:
  Relaxation() : world_(Metric(0.05), 0.0005) {
    world_.addFixed("upper", geometry::Shape::box({0.01, 0.6, 0.3}), at(0, 0.006 + 0.15));
    world_.addFixed("lower", geometry::Shape::box({0.01, 0.6, 0.3}), at(0, -0.006 - 0.15));
    world_.setMovable("bar", geometry::Shape::box({0.004, 0.08, 0.01}));
    world_.setWorkspace({-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1});
  }
  collision::CollisionWorld world_;
};

TEST_F(Relaxation, DepthsComeFromEachBodysThinnestWallCappedByL) {
  RelaxationParams p;  // wall_fraction 0.4, length_fraction 0.1
  const RelaxationLadder ladder(world_, p);
  EXPECT_DOUBLE_EQ(ladder.depthAtTop("bar"), 0.4 * 0.004);   // 1.6 mm, below 0.1 L = 5 mm
  EXPECT_DOUBLE_EQ(ladder.depthAtTop("upper"), 0.4 * 0.01);  // 4 mm
  p.length_fraction = 0.05;                                  // cap 2.5 mm
  const RelaxationLadder capped(world_, p);
  EXPECT_DOUBLE_EQ(capped.depthAtTop("upper"), 0.05 * 0.05);
  EXPECT_DOUBLE_EQ(capped.depthAtTop("bar"), 0.4 * 0.004);
}

TEST_F(Relaxation, LevelsErodeInProportionAndLevelZeroIsTheRealWorld) {
  const RelaxationLadder ladder(world_, {});
  ASSERT_EQ(ladder.levelCount(), 4);
  EXPECT_EQ(&ladder.world(0), &world_);
  for (int k = 1; k <= 4; ++k) {
    const double s = k / 4.0;
    const auto& bar = ladder.world(k).movable().shape->shape();
    ASSERT_EQ(bar.kind, geometry::Shape::Kind::kBox);
    EXPECT_NEAR(bar.box_size.z(), 0.01 - 2 * s * 0.0016, 1e-15);
    EXPECT_NEAR(bar.box_size.x(), 0.004 - 2 * s * 0.0016, 1e-15);
    EXPECT_NEAR(ladder.world(k).fixedBodies()[0].shape->shape().box_size.x(), 0.01 - 2 * s * 0.004, 1e-15);
    EXPECT_EQ(ladder.world(k).fixedBodies()[0].X_WB.p, world_.fixedBodies()[0].X_WB.p);
  }
}

TEST_F(Relaxation, TighteningRepairsAStretchOnlyTheRelaxedWorldAllows) {
  const RelaxationLadder ladder(world_, {});
  // Flat, 1.5 mm above the slot's centre line: 0.5 mm into the upper wall for real,
  // clear at the top level (the slot is 20 mm there, the bar 6.8 mm).
  const std::vector<Configuration> path{at(-0.05, 0.0015), at(0.05, 0.0015)};
  ASSERT_TRUE(ladder.world(4).isMotionValid(path[0], path[1]));
  ASSERT_FALSE(world_.isMotionValid(path[0], path[1]));
  seedOmpl(3);
  std::vector<Configuration> tightened = path;
  int repairs = 0;
  ASSERT_TRUE(ladder.tighten(0, tightened, repairs, 60.0, nullptr));
  EXPECT_GE(repairs, 1);
  EXPECT_EQ(tightened.front().p, path.front().p);
  EXPECT_EQ(tightened.back().p, path.back().p);
  expectValidStateByState(world_, tightened);
}

TEST_F(Relaxation, PlansThroughTheSlotAndTheSameSeedGivesTheSamePath) {
  // Standing up on both sides: the bar must lie down to pass and stand up again.
  const Configuration start = at(-0.06, 0, std::numbers::pi / 2), goal = at(0.06, 0, std::numbers::pi / 2);
  ASSERT_TRUE(world_.isValid(start) && world_.isValid(goal));
  ASSERT_FALSE(world_.isMotionValid(start, goal));
  const RelaxationLadder ladder(world_, {});
  seedOmpl(7);
  std::vector<double> levels;
  const RelaxationRun a =
      ladder.plan(start, goal, 120.0, nullptr, [&](const RelaxationProgress& p) { levels.push_back(p.level); });
  ASSERT_TRUE(a.solved()) << toString(a.status);
  // Reported after the top-level solve and at each level reached, down to the real world.
  ASSERT_GE(levels.size(), 5u);
  EXPECT_EQ(levels.front(), 1.0);
  EXPECT_EQ(levels.back(), 0.0);
  for (std::size_t i = 1; i < levels.size(); ++i) EXPECT_LT(levels[i], levels[i - 1]);
  EXPECT_EQ(a.level, 0);
  EXPECT_EQ(a.path.front().p, start.p);
  EXPECT_EQ(a.path.back().p, goal.p);
  expectValidStateByState(world_, a.path);
  seedOmpl(7);
  const RelaxationRun b = ladder.plan(start, goal, 120.0);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].p, b.path[i].p);
    EXPECT_EQ(a.path[i].q.coeffs(), b.path[i].q.coeffs());
  }
}

TEST_F(Relaxation, AnEndpointInvalidInTheRealWorldIsNeverRepairedAway) {
  const RelaxationLadder ladder(world_, {});
  std::vector<Configuration> path{at(0, 0.003), at(0.05, 0.003)};  // starts inside the slot's upper edge
  ASSERT_FALSE(world_.isValid(path[0]));
  int repairs = 0;
  EXPECT_FALSE(ladder.tighten(0, path, repairs, 10.0, nullptr));
  EXPECT_EQ(repairs, 0);
}

TEST_F(Relaxation, BadParametersAreRefusedNamingTheField) {
  RelaxationParams p;
  p.wall_fraction = 0.5;  // would turn a wall inside out
  try {
    RelaxationLadder ladder(world_, p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "wall_fraction");
  }
  p = {};
  p.levels = 0;
  EXPECT_THROW(RelaxationLadder(world_, p), InputError);
}

}  // namespace
}  // namespace regrip::roadmap
