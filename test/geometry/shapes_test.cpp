#include "regrip/geometry/shapes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "regrip/core/error.hpp"
#include "regrip/geometry/mesh_io.hpp"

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
