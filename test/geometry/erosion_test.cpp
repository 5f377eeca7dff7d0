// Eroded shapes (geometry/erosion.hpp): every face moved inward by the depth, checked
// against the shapes' own formulas -- a box's sides, a plate's thickness and hole
// radius, a torus' tube radius -- and the thickness estimate that bounds the depth.
#include "regrip/geometry/erosion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "regrip/geometry/shapes.hpp"

namespace regrip::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Erosion, ABoxPrimitiveLosesTwiceTheDepthOnEverySide) {
  const Shape s = erodedShape(Shape::box({0.1, 0.02, 0.004}), 0.001);
  ASSERT_EQ(s.kind, Shape::Kind::kBox);
  EXPECT_NEAR(s.box_size.x(), 0.098, 1e-15);
  EXPECT_NEAR(s.box_size.y(), 0.018, 1e-15);
  EXPECT_NEAR(s.box_size.z(), 0.002, 1e-15);
}

TEST(Erosion, ABoxMeshMovesEveryCornerInwardOnAllThreeAxes) {
  // The mitred offset of a box is the smaller box: each corner moves by the depth
  // along each of its three face normals (sqrt(3) depth in all).
  const Mesh m = erodedMesh(boxMesh({0.1, 0.06, 0.02}), 0.002);
  EXPECT_TRUE(m.isWatertight());
  for (const auto& v : m.vertices) {
    EXPECT_NEAR(std::abs(v.x()), 0.048, 1e-12);
    EXPECT_NEAR(std::abs(v.y()), 0.028, 1e-12);
    EXPECT_NEAR(std::abs(v.z()), 0.008, 1e-12);
  }
  EXPECT_NEAR(m.volume(), 0.096 * 0.056 * 0.016, 1e-12);
}

TEST(Erosion, APlateGetsThinnerAndItsHolesWider) {
  PlateParams P;
  P.width = 0.2;
  P.height = 0.14;
  P.thickness = 0.003;
  P.holes = {{{-0.05, 0.045}, 0.012}};
  P.hole_segments_per_side = 8;  // a 32-gon rim
  const Mesh before = plateWithHoles(P);
  const double d = 0.001;
  const Mesh after = erodedMesh(before, d);
  ASSERT_EQ(after.vertices.size(), before.vertices.size());
  const double n = 4 * P.hole_segments_per_side;
  std::vector<char> used(before.vertices.size(), 0);  // the tensor grid leaves points inside holes unused
  for (const auto& t : before.triangles)
    for (int k : t) used[k] = 1;
  int rim = 0;
  for (std::size_t i = 0; i < before.vertices.size(); ++i) {
    if (!used[i]) continue;
    const Eigen::Vector3d &a = before.vertices[i], &b = after.vertices[i];
    // The faces at y = +-t/2 move to +-(t/2 - d): the plate is t - 2d thick.
    EXPECT_NEAR(std::abs(b.y()), P.thickness / 2 - d, 1e-12);
    const double ra = std::hypot(a.x() + 0.05, a.z() - 0.045), rb = std::hypot(b.x() + 0.05, b.z() - 0.045);
    if (std::abs(ra - P.holes[0].radius) < 1e-9) {
      // A rim vertex of the 32-gon moves out by d through the mitre of its two wall
      // faces: by d / cos(phi / 2), phi the angle between them -- 2 pi / n on an even
      // polygon; the tensor grid spaces the rim unevenly, up to twice that.
      ++rim;
      EXPECT_GE(rb - ra, d - 1e-9);
      EXPECT_LE(rb - ra, d / std::cos(2 * kPi / n) + 1e-9);
    }
    // The outer walls move in by d.
    if (std::abs(std::abs(a.x()) - P.width / 2) < 1e-12) EXPECT_NEAR(std::abs(b.x()), P.width / 2 - d, 1e-12);
    if (std::abs(std::abs(a.z()) - P.height / 2) < 1e-12) EXPECT_NEAR(std::abs(b.z()), P.height / 2 - d, 1e-12);
  }
  EXPECT_EQ(rim, 2 * 32);  // both faces' rims
}

TEST(Erosion, ATorusTubeGetsThinnerByTheDepth) {
  TorusArcParams P;
  P.major_radius = 0.05;
  P.minor_radius = 0.004;
  P.gap_angle = 0.3;
  P.ring_segments = 96;
  P.tube_segments = 16;
  const double d = 0.003;
  const Mesh before = torusArc(P);
  const Mesh m = erodedMesh(before, d);
  EXPECT_TRUE(m.isWatertight());
  auto tubeRadius = [&](const Eigen::Vector3d& v) {  // distance from the tube's centre circle
    return std::hypot(std::hypot(v.x(), v.y()) - P.major_radius, v.z());
  };
  int tube = 0, cap = 0;
  for (std::size_t i = 0; i < before.vertices.size(); ++i) {
    const Eigen::Vector3d &a = before.vertices[i], &v = m.vertices[i];
    const double angle = std::abs(std::atan2(a.y(), a.x()));
    if (std::abs(angle - P.gap_angle / 2) < 1e-9) {
      // On an end cap, a plane through the ring's axis: the vertex moves d into the
      // ring, away from that plane -- the gap widens by 2 d.
      ++cap;
      const double s = a.y() > 0 ? 1 : -1;
      const Eigen::Vector3d n(-std::sin(s * P.gap_angle / 2), std::cos(s * P.gap_angle / 2), 0);
      EXPECT_NEAR(std::abs(n.dot(v)), d, 0.1 * d);
      continue;
    }
    if (std::abs(tubeRadius(a) - P.minor_radius) > 1e-9) continue;
    // The tube's 16-gon offset by d: its vertices end between r - d / cos(pi / 16)
    // and r - d from the centre (the ring's 96 segments bend it a little, within 1 %).
    ++tube;
    EXPECT_LE(tubeRadius(v), P.minor_radius - d + 0.01 * d);
    EXPECT_GE(tubeRadius(v), P.minor_radius - d / std::cos(kPi / 16) - 0.01 * d);
  }
  EXPECT_GT(tube, 1000);
  EXPECT_GE(cap, 2 * 16);
}

TEST(Erosion, ThinnestWallIsThePlatesThicknessAndTheTubesDiameter) {
  EXPECT_DOUBLE_EQ(thinnestWall(Shape::box({0.05, 0.012, 0.03})), 0.012);
  PlateParams P;
  P.thickness = 0.003;
  P.holes = {{{-0.05, 0.045}, 0.012}, {{0.05, 0.045}, 0.012}};
  EXPECT_NEAR(thinnestWall(Shape::fromMesh(plateWithHoles(P))), 0.003, 1e-12);
  TorusArcParams T;
  T.minor_radius = 0.004;
  T.tube_segments = 16;
  // Across the 16-gon tube, between opposite sides: 2 r cos(pi/16), up to 2 r.
  const double w = thinnestWall(Shape::fromMesh(torusArc(T)));
  EXPECT_GE(w, 2 * 0.004 * std::cos(kPi / 16) - 1e-4);
  EXPECT_LE(w, 2 * 0.004 + 1e-9);
}

TEST(Erosion, TheTipOfANeedleStaysWhereItIs) {
  // A needle: a tetrahedron 0.2 tall on a 10 mm equilateral base. Its side faces
  // are within 0.8 degrees of its axis, so their mitre lies ~69 d down the axis;
  // the erosion leaves a direction the planes barely constrain alone, and across
  // the axis the three normals cancel by symmetry: the tip does not move. The base
  // corners, where the base meets two sides, still move inward.
  Mesh m;
  const double s = 0.01, h = 0.2;
  m.vertices = {{0, 0, 0}, {s, 0, 0}, {s / 2, s * std::sqrt(3.0) / 2, 0}, {s / 2, s * std::sqrt(3.0) / 6, h}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  ASSERT_TRUE(m.isWatertight());
  ASSERT_GT(m.volume(), 0);
  const double d = 0.0005;
  const Mesh e = erodedMesh(m, d);
  EXPECT_LT((e.vertices[3] - m.vertices[3]).norm(), 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(e.vertices[i].z(), d, 1e-9);  // up off the base plane by d
}

TEST(Erosion, ZeroDepthChangesNothing) {
  const Mesh b = boxMesh({0.1, 0.2, 0.3});
  const Mesh e = erodedMesh(b, 0);
  for (std::size_t i = 0; i < b.vertices.size(); ++i) EXPECT_EQ(e.vertices[i], b.vertices[i]);
}

}  // namespace
}  // namespace regrip::geometry
