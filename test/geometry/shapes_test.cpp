#include "regrip/geometry/shapes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "regrip/core/error.hpp"
#include "regrip/geometry/mesh_io.hpp"
#include "regrip/geometry/ray_cast.hpp"

namespace regrip::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Shapes, BoxIsClosedWithTheRightVolume) {
  const Mesh m = boxMesh({0.1, 0.2, 0.3});
  EXPECT_TRUE(m.isWatertight());
  EXPECT_NEAR(m.volume(), 0.006, 1e-12);
}

TEST(Shapes, TorusArcIsWatertightAndHasTheArcVolume) {
  TorusArcParams P;
  P.major_radius = 0.05;
  P.minor_radius = 0.004;
  P.gap_angle = gapAngleForWidth(0.05, 0.004, 0.006);
  P.ring_segments = 256;
  P.tube_segments = 32;
  const Mesh m = torusArc(P);
  EXPECT_TRUE(m.isWatertight());
  // Pappus: volume of the arc = area of the tube disc * length of the centre arc.
  const double exact = kPi * P.minor_radius * P.minor_radius * P.major_radius * (2 * kPi - P.gap_angle);
  EXPECT_GT(m.volume(), 0.0);
  EXPECT_NEAR(m.volume(), exact, 0.01 * exact);
  // The gap: nothing of the mesh lies in the wedge around +x.
  for (const auto& v : m.vertices) {
    const double a = std::atan2(v.y(), v.x());
    EXPECT_GE(std::abs(a), P.gap_angle / 2 - 1e-9);
  }
}

TEST(Shapes, GapWidthIsMeasuredAtTheInnerEdge) {
  const double a = gapAngleForWidth(0.05, 0.004, 0.006);
  EXPECT_NEAR(2 * 0.046 * std::sin(a / 2), 0.006, 1e-12);
}

TEST(Shapes, ClosedTorusIsWatertight) {
  TorusArcParams P;
  P.gap_angle = 0.0;
  EXPECT_TRUE(torusArc(P).isWatertight());
}

TEST(Shapes, PlateWithHolesIsWatertightWithTheRightVolume) {
  PlateParams P;
  P.holes = {{{-0.05, 0.045}, 0.012}, {{0.05, 0.045}, 0.012}};
  P.hole_segments_per_side = 16;
  const Mesh m = plateWithHoles(P);
  EXPECT_TRUE(m.isWatertight());
  const double exact = P.thickness * (P.width * P.height - 2 * kPi * 0.012 * 0.012);
  EXPECT_GT(m.volume(), 0.0);
  EXPECT_NEAR(m.volume(), exact, 0.002 * exact);
}

TEST(Shapes, PlateRejectsHolesOutsideOrOverlapping) {
  PlateParams P;
  P.holes = {{{0.095, 0.0}, 0.012}};
  EXPECT_THROW(plateWithHoles(P), InputError);
  P.holes = {{{0.0, 0.0}, 0.012}, {{0.01, 0.0}, 0.012}};
  EXPECT_THROW(plateWithHoles(P), InputError);
}

// The twisted bar (docs/puzzle.md, "The twisted-bar puzzle"). Expected values from
// the geometry: a slab between two stations is a prismatoid (every vertex in its two
// end planes), so its volume is h/6 (A0 + 4 Am + A1) exactly. Its ends are the
// w x t rectangle; its middle section is the polygon through the midpoints of the
// lateral edges: the rectangle's vertices c_k become cos(d) c_k (d = half the turn
// between stations) and the diagonals' midpoints move in (or out) by sin(d) times the
// edge, which gives Am = cos(d) (cos(d) A -/+ sin(d) sum |e_k|^2 / 4) for the two
// diagonal directions. Alternating them over an even number of slabs cancels the
// second terms: V = length A (1 + 2 cos^2 d) / 3.
double twistedBarVolume(const TwistedBarParams& P) {
  const double d = P.twist / (2.0 * P.segments);
  return P.length * P.width * P.thickness * (1 + 2 * std::cos(d) * std::cos(d)) / 3;
}

TEST(TwistedBar, IsWatertightWithThePrismatoidVolume) {
  for (const double twist : {kPi / 2, -kPi / 3, 2 * kPi}) {
    for (const int segments : {2, 16, 96}) {
      TwistedBarParams P;
      P.length = 0.2;
      P.width = 0.05;
      P.thickness = 0.012;
      P.twist = twist;
      P.segments = segments;
      P.width_segments = 5;
      P.thickness_segments = 3;
      const Mesh m = twistedBar(P);
      SCOPED_TRACE(testing::Message() << "twist " << twist << ", segments " << segments);
      EXPECT_TRUE(m.isWatertight());
      EXPECT_NEAR(m.volume(), twistedBarVolume(P), 1e-12 * twistedBarVolume(P));
      // Stations x (width + thickness) x 2 vertices, plus the two cap centres.
      EXPECT_EQ(m.vertices.size(), std::size_t((segments + 1) * 2 * (5 + 3) + 2));
    }
  }
}

TEST(TwistedBar, KeepsTheSectionAreaAsTheSegmentsGrow) {
  // The smooth bar's volume is length * width * thickness whatever the twist
  // (Cavalieri: every section is the same rectangle, turned).
  TwistedBarParams P;
  P.segments = 96;
  const double smooth = P.length * P.width * P.thickness;
  EXPECT_NEAR(twistedBar(P).volume(), smooth, 1e-4 * smooth);
  P.twist = 0;  // a box
  EXPECT_NEAR(twistedBar(P).volume(), smooth, 1e-15);
}

TEST(TwistedBar, BoundsAreThoseOfTheTurnedRectangles) {
  TwistedBarParams P;  // 90 degrees over 96 slabs: the stations turn from -45 to +45 degrees
  const Mesh m = twistedBar(P);
  const auto [lo, hi] = m.bounds();
  const double a = P.width / 2, b = P.thickness / 2;
  double ymax = 0, zmax = 0;
  for (int i = 0; i <= P.segments; ++i) {
    const double th = P.twist * (double(i) / P.segments - 0.5);
    // A rectangle turned by th reaches a |cos| + b |sin| along y, a |sin| + b |cos| along z.
    ymax = std::max(ymax, a * std::abs(std::cos(th)) + b * std::abs(std::sin(th)));
    zmax = std::max(zmax, a * std::abs(std::sin(th)) + b * std::abs(std::cos(th)));
  }
  EXPECT_NEAR(hi.x(), P.length / 2, 1e-15);
  EXPECT_NEAR(lo.x(), -P.length / 2, 1e-15);
  EXPECT_NEAR(hi.y(), ymax, 1e-15);
  EXPECT_NEAR(lo.y(), -ymax, 1e-15);
  EXPECT_NEAR(hi.z(), zmax, 1e-15);
  EXPECT_NEAR(lo.z(), -zmax, 1e-15);
  // The +-45 degree end sections reach (a + b) / sqrt 2 along z; in between, along y,
  // the maximum sqrt(a^2 + b^2) at atan(b / a) to within the stations' spacing.
  EXPECT_NEAR(zmax, (a + b) / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(ymax, std::hypot(a, b), 1e-6);
}

TEST(TwistedBar, HoldsTheTurnedSectionAndNothingBeyond) {
  // A point of station x, at (u, v) in the section's own axes, turned by twist * x /
  // length: inside the mesh when well within the rectangle, outside when beyond it.
  TwistedBarParams P;
  const Mesh m = twistedBar(P);
  const double a = P.width / 2, b = P.thickness / 2;
  for (const double x : {-0.09, -0.0312, 0.0, 0.047, 0.0951}) {
    const double th = P.twist * x / P.length;
    auto at = [&](double u, double v) {
      return Eigen::Vector3d(x, std::cos(th) * u - std::sin(th) * v, std::sin(th) * u + std::cos(th) * v);
    };
    SCOPED_TRACE(testing::Message() << "x " << x);
    EXPECT_TRUE(containsPoint(m, at(0.9 * a, 0.8 * b)));
    EXPECT_TRUE(containsPoint(m, at(-0.95 * a, -0.3 * b)));
    EXPECT_FALSE(containsPoint(m, at(1.05 * a, 0.0)));
    EXPECT_FALSE(containsPoint(m, at(0.0, 1.3 * b)));
    // The section untwisted (the bar without its twist) sticks out at the width's end
    // wherever the section is turned by more than a few degrees.
    if (std::abs(th) > 0.2) {
      EXPECT_FALSE(containsPoint(m, Eigen::Vector3d(x, 0.95 * a, 0.0)));
    }
  }
}

TEST(TwistedBar, RefusesBadSizesNamingTheField) {
  TwistedBarParams P;
  P.thickness = 0;
  try {
    twistedBar(P);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "thickness");
  }
  P = {};
  P.segments = 7;
  EXPECT_THROW(twistedBar(P), InputError);
}

TEST(MeshIo, ObjRoundTripThroughAssimp) {
  const auto dir = std::filesystem::temp_directory_path() / "regrip_mesh_io_test";
  std::filesystem::create_directories(dir);
  const Mesh box = boxMesh({0.1, 0.2, 0.3});
  writeObj(dir / "box.obj", box, "box");
  const Mesh back = loadMesh(dir / "box.obj");
  EXPECT_EQ(back.triangleCount(), box.triangleCount());
  EXPECT_NEAR(back.volume(), box.volume(), 1e-9);
  const Mesh mm = loadMesh(dir / "box.obj", 1000.0);
  EXPECT_NEAR(mm.volume() / (box.volume() * 1e9), 1.0, 1e-6);
  std::filesystem::remove_all(dir);
}

TEST(MeshIo, ReadsStlAndDae) {
  const std::string data = REGRIP_TEST_DATA;
  const Mesh stl = loadMesh(data + "/meshes/tetra.stl");
  EXPECT_EQ(stl.triangleCount(), 4u);
  EXPECT_NEAR(std::abs(stl.volume()), 1.0 / 6.0, 1e-9);
  const Mesh dae = loadMesh(data + "/meshes/tetra.dae");
  EXPECT_EQ(dae.triangleCount(), 4u);
  EXPECT_NEAR(std::abs(dae.volume()), 1.0 / 6.0, 1e-9);
}

TEST(MeshIo, MissingAndMalformedFilesNameTheFile) {
  try {
    loadMesh("/nonexistent/ring.stl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/ring.stl"), std::string::npos);
  }
  const auto bad = std::filesystem::temp_directory_path() / "regrip_bad_mesh.obj";
  { std::ofstream(bad) << "this is not a mesh\n"; }
  EXPECT_THROW(loadMesh(bad), InputError);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace regrip::geometry
