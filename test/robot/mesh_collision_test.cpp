// Mesh collision elements as hulls or triangles (robot/mesh_collision.hpp; docs/robot.md,
// "Mesh collision"): the hull's deviation from the mesh, and what each mode answers.
#include "regrip/robot/mesh_collision.hpp"

#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

#include "regrip/geometry/shapes.hpp"
#include "regrip/geometry/tessellate.hpp"

namespace regrip::robot {
namespace {

using Eigen::Vector3d;

// A U: a base 10 x 2 x 2 cm and two prongs 2 x 2 x 8 cm on its ends, 6 cm apart inside.
geometry::Mesh uShape() {
  geometry::Mesh u;
  u.append(geometry::boxMesh({0.10, 0.02, 0.02}), Configuration(Vector3d(0, 0, 0.01), Eigen::Quaterniond::Identity()));
  for (double x : {-0.04, 0.04})
    u.append(geometry::boxMesh({0.02, 0.02, 0.08}),
             Configuration(Vector3d(x, 0, 0.06), Eigen::Quaterniond::Identity()));
  return u;
}

bool collides(const MeshCollisionGeometry& g, const Vector3d& p, double r) {
  const fcl::Sphered ball(r);
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.translation() = p;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(g.fcl.get(), fcl::Transform3d::Identity(), &ball, X, request, result);
  return result.isCollision();
}

TEST(MeshCollision, HullOfAUStandsHalfTheGapOffTheMesh) {
  // The hull is the U's bounding box, 10 x 2 x 10 cm; its lid spans the 6 cm gap between the
  // prongs, whose middle is 3 cm from the nearest prong: the deviation.
  const auto g = meshCollisionGeometry(uShape(), MeshCollision::kHull);
  ASSERT_NE(g.hull, nullptr);
  EXPECT_EQ(g.hull->vertices.size(), 8u);
  EXPECT_NEAR(g.hull->volume(), 0.10 * 0.02 * 0.10, 1e-12);
  EXPECT_NEAR(g.hull_deviation, 0.03, 1e-9);
}

TEST(MeshCollision, ConvexMeshHullDeviatesByNothing) {
  const auto sphere = geometry::tessellatedSphere(0.05);
  const auto g = meshCollisionGeometry(sphere, MeshCollision::kHull);
  ASSERT_NE(g.hull, nullptr);
  EXPECT_LT(g.hull_deviation, 1e-9);
  EXPECT_EQ(g.hull->vertices.size(), sphere.vertices.size());  // every vertex of a convex mesh is on its hull
}

TEST(MeshCollision, HullIsConservativeTheMeshTestsSurfaces) {
  const auto u = uShape();
  const auto hull = meshCollisionGeometry(u, MeshCollision::kHull);
  const auto mesh = meshCollisionGeometry(u, MeshCollision::kMesh);
  EXPECT_EQ(mesh.hull, nullptr);
  // A 1 cm ball in the gap, 2 cm clear of the prongs: only the hull reports it.
  EXPECT_TRUE(collides(hull, {0, 0, 0.07}, 0.01));
  EXPECT_FALSE(collides(mesh, {0, 0, 0.07}, 0.01));
  // Touching a prong: both.
  EXPECT_TRUE(collides(hull, {0.025, 0, 0.07}, 0.01));
  EXPECT_TRUE(collides(mesh, {0.025, 0, 0.07}, 0.01));
  // Well clear outside: neither.
  EXPECT_FALSE(collides(hull, {0, 0.05, 0.07}, 0.01));
  EXPECT_FALSE(collides(mesh, {0, 0.05, 0.07}, 0.01));
  // Wholly inside a prong, no surfaces crossing: the hull (a solid) reports it, the BVH (a
  // surface) does not (docs/robot.md).
  EXPECT_TRUE(collides(hull, {0.04, 0, 0.06}, 0.002));
  EXPECT_FALSE(collides(mesh, {0.04, 0, 0.06}, 0.002));
}

TEST(MeshCollision, FlatMeshKeepsItsTriangles) {
  geometry::Mesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  flat.triangles = {{0, 1, 2}, {0, 2, 3}};
  const auto g = meshCollisionGeometry(flat, MeshCollision::kHull);
  EXPECT_EQ(g.hull, nullptr);
  EXPECT_NE(g.fcl, nullptr);
  EXPECT_FALSE(g.note.empty());
  EXPECT_TRUE(collides(g, {0.5, 0.5, 0.0005}, 0.001));
}

TEST(MeshCollision, AutoKeepsTheTrianglesWhereTheHullStandsTooFarOff) {
  // The U's hull is 30 mm off it, over the 2 mm bound: its triangles are checked, so the
  // ball in the gap is clear, as on the mesh; the sphere's hull is the sphere: used.
  const auto u = meshCollisionGeometry(uShape(), MeshCollision::kAuto);
  EXPECT_EQ(u.hull, nullptr);
  EXPECT_NEAR(u.hull_deviation, 0.03, 1e-9);
  EXPECT_FALSE(collides(u, {0, 0, 0.07}, 0.01));
  EXPECT_TRUE(collides(u, {0.025, 0, 0.07}, 0.01));
  const auto ball = meshCollisionGeometry(geometry::tessellatedSphere(0.05), MeshCollision::kAuto);
  EXPECT_NE(ball.hull, nullptr);
  // The bound is the caller's: at 5 cm the U's hull is used.
  EXPECT_NE(meshCollisionGeometry(uShape(), MeshCollision::kAuto, 0.05).hull, nullptr);
}

TEST(MeshCollision, ModeNames) {
  EXPECT_EQ(parseMeshCollision("auto"), MeshCollision::kAuto);
  EXPECT_STREQ(toString(MeshCollision::kAuto), "auto");
  EXPECT_EQ(parseMeshCollision("hull"), MeshCollision::kHull);
  EXPECT_EQ(parseMeshCollision("mesh"), MeshCollision::kMesh);
  EXPECT_EQ(parseMeshCollision("bvh"), std::nullopt);
  EXPECT_STREQ(toString(MeshCollision::kMesh), "mesh");
}

}  // namespace
}  // namespace regrip::robot
