// WorldOracle::firstInvalidFraction -- where a cost bump lands on an invalid edge
// (object_planning/lazy_planner.hpp) -- against geometry worked out by hand.
#include <gtest/gtest.h>

#include "regrip/core/interpolation.hpp"
#include "regrip/geometry/shapes.hpp"
#include "regrip/object_planning/lazy_planner.hpp"

namespace regrip::object_planning {
namespace {

Configuration at(double x, double y) { return {{x, y, 0}, Eigen::Quaterniond::Identity()}; }

// A 2 mm cube moves along x from 0 to 0.4 m; a wall 10 mm thick is centred at
// x = 0.3. The cube first touches the wall when its centre reaches
// 0.3 - 0.005 - 0.001 = 0.294, i.e. at t* = 0.294 / 0.4 = 0.735. The oracle
// returns the first invalid state the motion check visits (steps of the world's
// 1 mm resolution, 400 of them): within one step after t*.
TEST(WorldOracle, FirstInvalidFractionIsWhereTheMotionFirstHitsTheWall) {
  collision::CollisionWorld world(Metric(0.01), 0.001);
  world.setMovable("cube", geometry::Shape::box({0.002, 0.002, 0.002}));
  world.setWorkspace(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
  world.addFixed("wall", geometry::Shape::box({0.01, 0.2, 0.2}), at(0.3, 0));
  const WorldOracle oracle(world);
  const Configuration a = at(0, 0), b = at(0.4, 0);
  ASSERT_FALSE(oracle.motionValid(a, b));
  const double t_star = 0.294 / 0.4, step = 1.0 / 400;
  const double t = oracle.firstInvalidFraction(a, b);
  EXPECT_GE(t, t_star - 1e-9);
  EXPECT_LE(t, t_star + step + 1e-9);
  // At t the cube touches the wall (certified motions count a touch as a collision,
  // docs/collision.md): the step into t is not free, the state before it is.
  EXPECT_FALSE(world.isMotionValid(interpolate(a, b, t - step), interpolate(a, b, t)));
  EXPECT_TRUE(world.isValid(interpolate(a, b, t - step)));
  // From the other side the wall starts at 0.306: t* = (0.4 - 0.306) / 0.4 = 0.235.
  const double back = oracle.firstInvalidFraction(b, a);
  EXPECT_GE(back, 0.094 / 0.4 - 1e-9);
  EXPECT_LE(back, 0.094 / 0.4 + step + 1e-9);
}

}  // namespace
}  // namespace regrip::object_planning
