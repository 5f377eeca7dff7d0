#include "regrip/collision/world.hpp"

#include <gtest/gtest.h>

#include "regrip/geometry/shapes.hpp"

namespace regrip::collision {
namespace {

using geometry::Shape;

// A 2 cm wall at x in [0.09, 0.11]; a 1 cm cube moves along x.
CollisionWorld wallWorld(double resolution = 0.001) {
  CollisionWorld w(Metric(0.01), resolution);
  w.addFixed("wall", Shape::box({0.02, 1.0, 1.0}), {{0.1, 0, 0}, Eigen::Quaterniond::Identity()});
  w.setMovable("cube", Shape::fromMesh(geometry::boxMesh({0.01, 0.01, 0.01})));
  return w;
}

Configuration at(double x, double y = 0) { return {{x, y, 0}, Eigen::Quaterniond::Identity()}; }

TEST(CollisionWorld, StatesAgainstPrimitiveAndMesh) {
  auto w = wallWorld();
  EXPECT_TRUE(w.isValid(at(0.0)));
  EXPECT_FALSE(w.isValid(at(0.1)));
  EXPECT_EQ(w.check(at(0.1)).hit, "wall");
  EXPECT_TRUE(w.isValid(at(0.0845)));   // 0.5 mm short of the wall
  EXPECT_FALSE(w.isValid(at(0.0855)));  // 0.5 mm into it
  // The same wall as a mesh gives the same answers.
  CollisionWorld m(Metric(0.01), 0.001);
  m.addFixed("wall", Shape::fromMesh(geometry::boxMesh({0.02, 1.0, 1.0})),
             {{0.1, 0, 0}, Eigen::Quaterniond::Identity()});
  m.setMovable("cube", Shape::box({0.01, 0.01, 0.01}));
  EXPECT_TRUE(m.isValid(at(0.0845)));
  EXPECT_FALSE(m.isValid(at(0.0855)));
}

TEST(CollisionWorld, MotionThroughAThinWallIsCaughtAtTheResolution) {
  // A 2 mm wall: a motion across it collides only part-way; a coarse check with
  // steps of 5 cm would jump it, the scene's 1 mm resolution does not.
  CollisionWorld w(Metric(0.01), 0.001);
  w.addFixed("sheet", Shape::box({0.002, 1.0, 1.0}), Configuration::identity());
  w.setMovable("cube", Shape::box({0.001, 0.001, 0.001}));
  EXPECT_TRUE(w.isValid(at(-0.05)));
  EXPECT_TRUE(w.isValid(at(0.05)));
  EXPECT_FALSE(w.isMotionValid(at(-0.05), at(0.05)));
  EXPECT_NEAR(w.validFraction(at(-0.05), at(0.05)), 0.48, 0.011);
  EXPECT_TRUE(w.isMotionValid(at(-0.05), at(-0.05, 0.1)));  // parallel to the sheet
  CollisionWorld coarse(Metric(0.01), 0.05);
  coarse.addFixed("sheet", Shape::box({0.002, 1.0, 1.0}), Configuration::identity());
  coarse.setMovable("cube", Shape::box({0.001, 0.001, 0.001}));
  // Sampled at 5 cm, 3 states would jump the sheet; a certified motion is free at
  // every instant, so the resolution no longer decides whether the sheet is seen.
  EXPECT_FALSE(coarse.isMotionValid(at(-0.05), at(0.06)));
  EXPECT_FALSE(w.isMotionValid(at(-0.05), at(0.06)));
}

TEST(CollisionWorld, AllowedCollisionsAndWorkspace) {
  auto w = wallWorld();
  w.allowCollision("wall");
  EXPECT_TRUE(w.isValid(at(0.1)));
  w.setWorkspace(Eigen::Vector3d::Constant(-0.05), Eigen::Vector3d::Constant(0.05));
  EXPECT_EQ(w.check(at(0.06)).hit, "workspace bounds");
  Configuration nan = at(0.0);
  nan.p.y() = std::nan("");
  EXPECT_FALSE(w.isValid(nan));
}

TEST(CollisionWorld, ReportSaysWhyAStateIsInvalid) {
  using Reason = StateReport::Reason;
  auto w = wallWorld();
  w.setWorkspace(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5));
  const StateReport free = w.check(at(0.0));
  EXPECT_TRUE(free.valid);
  EXPECT_EQ(free.reason, Reason::kFree);
  EXPECT_EQ(free.hit, "");
  const StateReport hit = w.check(at(0.1));  // the cube's centre inside the wall
  EXPECT_FALSE(hit.valid);
  EXPECT_EQ(hit.reason, Reason::kCollision);
  EXPECT_EQ(hit.hit, "wall");
  // Outside the bounds and inside the wall at once: the bounds are checked first.
  w.setWorkspace(Eigen::Vector3d::Constant(-0.05), Eigen::Vector3d::Constant(0.05));
  const StateReport out = w.check(at(0.1));
  EXPECT_FALSE(out.valid);
  EXPECT_EQ(out.reason, Reason::kWorkspaceBounds);
  Configuration nan = at(0.0);
  nan.q.w() = std::nan("");
  const StateReport bad = w.check(nan);
  EXPECT_FALSE(bad.valid);
  EXPECT_EQ(bad.reason, Reason::kNotFinite);
  EXPECT_EQ(bad.hit, "not finite");
}

TEST(CollisionWorld, CountsChecks) {
  auto w = wallWorld();
  w.resetCounters();
  (void)w.isValid(at(0.0));
  (void)w.isValid(at(0.0));
  EXPECT_EQ(w.stateChecks(), 2u);
  // The end state, the 9 states between at the 1 mm resolution, then one state of
  // the certifier at the start: the wall is 85 mm away, more than the whole 10 mm
  // motion can bring any point of the cube.
  (void)w.isMotionValid(at(0.0), at(0.0, 0.01));
  EXPECT_EQ(w.stateChecks(), 13u);
  EXPECT_EQ(w.motionChecks(), 1u);
  const CollisionWorld copy(w);  // a copy starts its own count
  EXPECT_EQ(copy.stateChecks(), 0u);
}

TEST(CollisionWorld, RejectsDuplicateNames) {
  auto w = wallWorld();
  EXPECT_THROW(w.addFixed("wall", Shape::box({1, 1, 1}), Configuration::identity()), std::logic_error);
}

}  // namespace
}  // namespace regrip::collision
