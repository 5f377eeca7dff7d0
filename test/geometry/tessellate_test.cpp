// Tessellated primitives, binary STL and convex hulls (geometry/tessellate.hpp, mesh_io.hpp,
// convex_hull.hpp): the expected values are the primitives' own formulas.
#include "regrip/geometry/tessellate.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "regrip/geometry/convex_hull.hpp"
#include "regrip/geometry/mesh_io.hpp"

namespace regrip::geometry {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

double nearestFacePlane(const Mesh& m) {
  double d = 1e9;
  for (const auto& t : m.triangles) {
    const Vector3d& a = m.vertices[t[0]];
    const Vector3d n = (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a).normalized();
    d = std::min(d, n.dot(a));  // signed: outward faces of a mesh around the origin are > 0
  }
  return d;
}

double farthestVertex(const Mesh& m) {
  double r = 0;
  for (const auto& v : m.vertices) r = std::max(r, v.norm());
  return r;
}

TEST(Tessellate, SegmentsMeetTheChordTolerance) {
  TessellationParams p;
  p.chord_tolerance = 1e-4;
  for (double r : {0.01, 0.045, 0.085, 0.3}) {
    const int n = segmentsForTolerance(r, p);
    EXPECT_LE(r * (1 - std::cos(kPi / n)), p.chord_tolerance * (1 + 1e-12)) << r;
    if (n > p.min_segments) EXPECT_GT(r * (1 - std::cos(kPi / (n - 1))), p.chord_tolerance) << r;
  }
  p.chord_tolerance = 1.0;  // coarser than the circle: the floor applies
  EXPECT_EQ(segmentsForTolerance(0.05, p), p.min_segments);
}

TEST(Tessellate, BoxIsExactWatertightAndSplitToTheEdgeLength) {
  TessellationParams p;
  p.max_edge = 0.02;
  const Vector3d size(0.09, 0.05, 0.01);
  const Mesh m = tessellatedBox(size, p);
  EXPECT_TRUE(m.isWatertight());
  EXPECT_NEAR(m.volume(), size.prod(), 1e-15);
  // ceil(0.09/0.02) = 5, ceil(0.05/0.02) = 3, 1 division: faces 5x3, 3x1, 1x5, each twice, 2 triangles a cell.
  EXPECT_EQ(m.triangleCount(), std::size_t(2 * 2 * (5 * 3 + 3 * 1 + 1 * 5)));
  for (const auto& v : m.vertices) EXPECT_TRUE(((v.cwiseAbs() - size / 2).array().abs() < 1e-15).any());
}

TEST(Tessellate, CircumscribedSphereContainsTheBallInscribedLiesOnIt) {
  TessellationParams p;
  p.chord_tolerance = 2e-4;
  const double r = 0.06;
  const Mesh out = tessellatedSphere(r, p);
  EXPECT_TRUE(out.isWatertight());
  EXPECT_GE(nearestFacePlane(out), r);                        // every face at or beyond the sphere
  EXPECT_LT(farthestVertex(out) - r, 3 * p.chord_tolerance);  // and not far beyond
  EXPECT_GT(out.volume(), 4.0 / 3 * kPi * r * r * r);
  p.fit = Fit::kInscribed;
  const Mesh in = tessellatedSphere(r, p);
  EXPECT_TRUE(in.isWatertight());
  for (const auto& v : in.vertices) EXPECT_NEAR(v.norm(), r, 1e-15);
  EXPECT_LT(in.volume(), 4.0 / 3 * kPi * r * r * r);
  EXPECT_GT(nearestFacePlane(in), r - 3 * p.chord_tolerance);
}

TEST(Tessellate, CircumscribedCylinderIsTheTangentPrism) {
  TessellationParams p;
  p.chord_tolerance = 2e-4;
  p.max_edge = 0.02;
  const double r = 0.07, l = 0.16;
  const int n = segmentsForTolerance(r, p);
  const Mesh m = tessellatedCylinder(r, l, p);
  EXPECT_TRUE(m.isWatertight());
  // The prism of n sides tangent to the circle: area n r^2 tan(pi / n).
  EXPECT_NEAR(m.volume(), n * r * r * std::tan(kPi / n) * l, 3e-6 * m.volume());  // + the 1e-6 float margin
  for (const auto& v : m.vertices) EXPECT_LE(std::hypot(v.x(), v.y()), r / std::cos(kPi / n) * (1 + 1e-5));
  p.fit = Fit::kInscribed;
  const Mesh in = tessellatedCylinder(r, l, p);
  // The inscribed prism: area n r^2 sin(2 pi / n) / 2.
  EXPECT_NEAR(in.volume(), n * r * r * std::sin(2 * kPi / n) / 2 * l, 1e-9);
}

TEST(MeshIo, BinaryStlRoundTripsThroughAssimp) {
  const Mesh m = tessellatedCylinder(0.045, 0.09);
  const auto file = std::filesystem::temp_directory_path() / "regrip_tessellate_test.stl";
  writeStl(file, m, "regrip test");
  EXPECT_EQ(std::filesystem::file_size(file), 84 + 50 * m.triangleCount());  // the binary STL layout
  const Mesh back = loadMesh(file);
  std::filesystem::remove(file);
  ASSERT_EQ(back.triangleCount(), m.triangleCount());
  // (assimp keeps STL's per-face normals, so it does not weld the triangles' corners: the
  // volume, a sum over triangles, is the check.)
  EXPECT_NEAR(back.volume(), m.volume(), 1e-6 * m.volume());
}

TEST(ConvexHull, CubeCornersOfAGridAndTheirOrientation) {
  // A 3x3x3 grid: the hull is the unit cube, its 8 corners; interior and face points dropped.
  std::vector<Vector3d> pts;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) pts.emplace_back(0.5 * i, 0.5 * j, 0.5 * k);
  const auto h = convexHull(pts);
  ASSERT_TRUE(h.ok()) << h.message;
  EXPECT_EQ(h.hull.vertices.size(), 8u);
  EXPECT_EQ(h.hull.triangleCount(), 12u);
  EXPECT_TRUE(h.hull.isWatertight());
  EXPECT_NEAR(h.hull.volume(), 1.0, 1e-12);  // positive: faces outward
}

TEST(ConvexHull, FlatInputIsDegenerate) {
  std::vector<Vector3d> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.2, 0}};
  const auto h = convexHull(pts);
  EXPECT_EQ(h.status, ConvexHullResult::Status::kDegenerate);
  EXPECT_FALSE(h.message.empty());
  EXPECT_EQ(convexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).status, ConvexHullResult::Status::kDegenerate);
}

}  // namespace
}  // namespace regrip::geometry
