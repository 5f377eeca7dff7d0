// Distance and penetration depth (collision/proximity.hpp) of boxes whose gap or
// overlap is known.
#include "regrip/collision/proximity.hpp"

#include <gtest/gtest.h>

#include "regrip/collision/world.hpp"
#include "regrip/geometry/shapes.hpp"

namespace regrip::collision {
namespace {

Configuration at(double x) { return Configuration(Eigen::Vector3d(x, 0, 0), Eigen::Quaterniond::Identity()); }

TEST(Proximity, DistanceWhenApartDepthWhenOverlapping) {
  const CollisionShape box(geometry::Shape::box(Eigen::Vector3d::Constant(0.02)));  // half side 10 mm
  const CollisionShape mesh(geometry::Shape::fromMesh(geometry::boxMesh(Eigen::Vector3d::Constant(0.02))));
  for (const CollisionShape* other : {&box, &mesh}) {
    // Centres 23 mm apart: 3 mm between the faces.
    const Proximity apart = proximity(*box.fcl(), at(0), *other, at(0.023));
    EXPECT_NEAR(apart.distance, 0.003, 2e-5);
    EXPECT_EQ(apart.depth, 0);
    EXPECT_FALSE(apart.overlapping());
    // Centres 18 mm apart: 2 mm overlap.
    const Proximity in = proximity(*box.fcl(), at(0), *other, at(0.018));
    EXPECT_EQ(in.distance, 0);
    EXPECT_NEAR(in.depth, 0.002, 2e-5);
    EXPECT_TRUE(in.overlapping());
    EXPECT_TRUE(collide(*box.fcl(), at(0), *other, at(0.018)));
    EXPECT_FALSE(collide(*box.fcl(), at(0), *other, at(0.023)));
  }
}

}  // namespace
}  // namespace regrip::collision
