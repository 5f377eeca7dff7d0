// Rays and inside tests on meshes (geometry/ray_cast.hpp), against a cube whose
// faces are known.
#include "regrip/geometry/ray_cast.hpp"

#include <gtest/gtest.h>

#include "regrip/geometry/shapes.hpp"

namespace regrip::geometry {
namespace {

TEST(RayCast, ARayFromInsideACubeLeavesByTheFaceAhead) {
  const Mesh cube = boxMesh(Eigen::Vector3d(0.02, 0.04, 0.06));  // half sides 10, 20, 30 mm
  const auto hit = castRay(cube, Eigen::Vector3d(0.001, 0, 0), Eigen::Vector3d(3, 0, 0));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 0.009, 1e-12);
  EXPECT_NEAR(hit->normal.x(), 1.0, 1e-12);  // the +x face, outward
  const auto up = castRay(cube, Eigen::Vector3d(0, 0.005, -0.03), Eigen::Vector3d::UnitZ(), 1e-9);
  ASSERT_TRUE(up);  // from the bottom face: t_min skips it, the top is 60 mm on
  EXPECT_NEAR(up->t, 0.06, 1e-12);
  EXPECT_FALSE(castRay(cube, Eigen::Vector3d(0.05, 0, 0), Eigen::Vector3d::UnitX()));
}

TEST(RayCast, ContainsPointByParity) {
  const Mesh cube = boxMesh(Eigen::Vector3d::Constant(0.02));
  EXPECT_TRUE(containsPoint(cube, Eigen::Vector3d(0.009, -0.009, 0.0)));
  EXPECT_TRUE(containsPoint(cube, Eigen::Vector3d::Zero()));  // rays through the centre meet no edge
  EXPECT_FALSE(containsPoint(cube, Eigen::Vector3d(0.011, 0, 0)));
  EXPECT_FALSE(containsPoint(cube, Eigen::Vector3d(0, 0, -0.5)));
  TorusArcParams p;
  const Mesh ring = torusArc(p);
  EXPECT_TRUE(containsPoint(ring, Eigen::Vector3d(0, 0.05, 0)));       // on the tube's centre circle
  EXPECT_FALSE(containsPoint(ring, Eigen::Vector3d::Zero()));          // the ring's hole
  EXPECT_FALSE(containsPoint(ring, Eigen::Vector3d(0, 0.05, 0.005)));  // above the 4 mm tube
}

TEST(RayCast, TriangleAreaAndNormal) {
  Mesh m;
  m.vertices = {Eigen::Vector3d::Zero(), Eigen::Vector3d(0.03, 0, 0), Eigen::Vector3d(0, 0.04, 0)};
  m.triangles = {{0, 1, 2}};
  EXPECT_NEAR(triangleArea(m, 0), 0.5 * 0.03 * 0.04, 1e-15);
  EXPECT_NEAR(triangleNormal(m, 0).z(), 1.0, 1e-12);
}

}  // namespace
}  // namespace regrip::geometry
