// Antipodal grasp sampling (grasps/antipodal.hpp). Expected values from the shapes:
// a cube's antipodal pairs lie on opposite faces, the ring's across its tube.
#include "regrip/grasps/antipodal.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "fixture.hpp"
#include "regrip/core/error.hpp"
#include "regrip/geometry/shapes.hpp"
#include "regrip/grasps/touch.hpp"

namespace regrip::grasps {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

const robot::RobotModel& model() { return *test::Bundled::get().robot.model; }

TEST(Antipodal, OnACubeEveryGraspClosesOnTwoOppositeFacesAcrossItsMiddle) {
  const geometry::Mesh cube = geometry::boxMesh(Eigen::Vector3d::Constant(0.03));
  AntipodalParams p;
  p.count = 12;
  const AntipodalResult r = sampleAntipodalGrasps(model(), cube, "box", p);
  ASSERT_EQ(r.status, AntipodalResult::Status::kComplete);
  ASSERT_EQ(r.set.grasps.size(), 12u);
  EXPECT_EQ(r.not_antipodal, 0);  // opposite faces are parallel
  for (const Grasp& g : r.set.grasps) {
    EXPECT_NEAR(g.opening, 0.03, 1e-9) << g.id;
    EXPECT_NEAR(g.pre_grasp_opening, 0.052, 1e-9) << g.id;  // + 2 x 11 mm
    const Eigen::Matrix3d R = g.grasp_pose.q.toRotationMatrix();
    const Eigen::Vector3d y = R.col(1);
    int axis = 0;
    y.cwiseAbs().maxCoeff(&axis);
    EXPECT_NEAR(std::abs(y[axis]), 1.0, 1e-9) << g.id << ": closes along a face normal";
    EXPECT_NEAR(g.grasp_pose.p[axis], 0.0, 1e-9) << g.id << ": halfway between the faces";
    EXPECT_NEAR(R.col(0).dot(y), 0.0, 1e-9);
    EXPECT_EQ(g.arms, (std::vector<std::string>{"left", "right"}));
  }
  GraspSet set = r.set;
  EXPECT_EQ(checkTouch(set, model(), geometry::Shape::box(Eigen::Vector3d::Constant(0.03))).failures(), 0);
}

TEST(Antipodal, OnTheRingItFindsTheHandWrittenKindsAcrossTheTube) {
  const auto& b = test::Bundled::get();
  const geometry::Shape& ring = b.puzzle.scene.movable.shape;
  AntipodalParams p;
  p.count = 48;
  const AntipodalResult r = sampleAntipodalGrasps(model(), *ring.mesh, "ring", p);
  ASSERT_EQ(r.status, AntipodalResult::Status::kComplete);
  const double R0 = 0.05, r0 = 0.004;
  int aligned = 0, side = 0;
  std::set<int> sectors;
  const double c20 = std::cos(20 * kPi / 180);
  for (const Grasp& g : r.set.grasps) {
    // Across the 16-sided tube: between opposite flats (2 r cos(pi / 16)) and vertices
    // (2 r); 0.1 mm less where a ray crosses into the next of the ring's 96 segments.
    EXPECT_GE(g.opening, 2 * r0 * std::cos(kPi / 16) - 1e-4) << g.id;
    EXPECT_LE(g.opening, 2 * r0 + 1e-6) << g.id;
    // The tool origin on the tube's centre circle (within a quarter of its radius:
    // a ray along a facet's normal passes beside the centre by up to a facet's tilt).
    const Eigen::Vector3d c = g.grasp_pose.p;
    const double rho = std::hypot(c.x(), c.y());
    EXPECT_LT(std::hypot(rho - R0, c.z()), 0.001) << g.id;
    const Eigen::Vector3d radial(c.x() / rho, c.y() / rho, 0), axis = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d tangent = axis.cross(radial);
    const Eigen::Matrix3d Rt = g.grasp_pose.q.toRotationMatrix();
    const Eigen::Vector3d x = Rt.col(0), y = Rt.col(1);
    EXPECT_LT(std::abs(y.dot(tangent)), 0.05) << g.id << ": the fingers close across the tube";
    if (std::abs(y.dot(axis)) > c20 && x.dot(-radial) > c20) ++aligned;        // in the ring's plane, from outside
    if (std::abs(y.dot(radial)) > c20 && std::abs(x.dot(axis)) > c20) ++side;  // across the plane
    sectors.insert(int(std::floor((std::atan2(c.y(), c.x()) + kPi) / (kPi / 6))));
  }
  EXPECT_GE(aligned, 3);
  EXPECT_GE(side, 3);
  EXPECT_GE(sectors.size(), 8u) << "at several positions round the ring";
  // Loaded as the puzzle's set (the touch check at load included).
  const fs::path file = fs::temp_directory_path() / ("regrip_antipodal_" + std::to_string(::getpid()) + ".yaml");
  writeGraspSet(r.set, file);
  PuzzleRobot robot = b.robot;
  EXPECT_NO_THROW(useGraspSet(robot, b.puzzle, file));
  EXPECT_EQ(robot.grasps.grasps.size(), 48u);
  fs::remove(file);
}

TEST(Antipodal, TheSameSeedGivesTheSameSetAndAnotherSeedAnother) {
  const geometry::Mesh& ring = *test::Bundled::get().puzzle.scene.movable.shape.mesh;
  AntipodalParams p;
  p.count = 10;
  const std::string a = sampleAntipodalGrasps(model(), ring, "ring", p).set.hash();
  EXPECT_EQ(sampleAntipodalGrasps(model(), ring, "ring", p).set.hash(), a);
  p.seed = 2;
  EXPECT_NE(sampleAntipodalGrasps(model(), ring, "ring", p).set.hash(), a);
}

/// A bar 40 mm long (x) whose cross-section is a trapezoid 12 mm wide at its
/// bottom (z = 0) and 10 mm at its top (z = 100 mm): its long side faces lean in
/// by atan(1 / 100) each, 1.15 deg apart; its end faces are parallel.
geometry::Mesh taperedBar() {
  geometry::Mesh m;
  for (double x : {-0.02, 0.02})
    for (auto [y, z] : {std::pair{-0.006, 0.0}, std::pair{0.006, 0.0}, std::pair{0.005, 0.1}, std::pair{-0.005, 0.1}})
      m.vertices.emplace_back(x, y, z);
  auto quad = [&](int a, int b, int c, int d) {
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  };
  quad(0, 3, 2, 1);  // x = -0.02, seen from -x
  quad(4, 5, 6, 7);  // x = +0.02
  quad(0, 1, 5, 4);  // bottom
  quad(3, 7, 6, 2);  // top
  quad(1, 2, 6, 5);  // +y side
  quad(0, 4, 7, 3);  // -y side
  return m;
}

TEST(Antipodal, TheFrictionConeDecidesWhichFacePairsHold) {
  const geometry::Mesh bar = taperedBar();
  ASSERT_TRUE(bar.isWatertight());
  ASSERT_GT(bar.volume(), 0);
  AntipodalParams p;
  p.count = 40;
  p.max_samples = 1000;
  // Inside a 3 deg cone the side faces (1.15 deg apart) hold: grasps across y.
  p.friction_half_angle_deg = 3;
  const AntipodalResult wide = sampleAntipodalGrasps(model(), bar, "bar", p);
  int across_y = 0;
  for (const Grasp& g : wide.set.grasps) across_y += std::abs(g.grasp_pose.q.toRotationMatrix().col(1).y()) > 0.99;
  EXPECT_GT(across_y, 0) << wide.samples << " samples, " << wide.no_exit << " no exit, " << wide.not_antipodal
                         << " not antipodal, " << wide.width_refused << " width, " << wide.no_approach
                         << " no approach, " << wide.duplicates << " duplicates, " << wide.set.grasps.size();
  // A 0.5 deg cone: only the parallel end faces (40 mm apart) hold.
  p.friction_half_angle_deg = 0.5;
  const AntipodalResult narrow = sampleAntipodalGrasps(model(), bar, "bar", p);
  EXPECT_GT(narrow.not_antipodal, 0);
  for (const Grasp& g : narrow.set.grasps) {
    EXPECT_NEAR(std::abs(g.grasp_pose.q.toRotationMatrix().col(1).x()), 1.0, 1e-9) << g.id;
    EXPECT_NEAR(g.opening, 0.04, 1e-9) << g.id;
  }
}

TEST(Antipodal, ATipAtTheFlangeFindsNothingAndSaysTheToolFrameIsWhy) {
  // The arms' tip moved from the tool frame back to the wrist flange (0.18 m behind
  // it), as a robot whose SRDF chain ends at the flange: the fingertips never reach
  // the cube where the "tool frame" is put, so every sample fails the touch check.
  std::ifstream in(test::repoData() / "robots" / "pr2_arms" / "groups.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string groups = text.str();
  for (const std::string side : {"l", "r"}) {
    const std::string tool = "tip_link: " + side + "_gripper_tool_frame";
    ASSERT_NE(groups.find(tool), std::string::npos);
    groups.replace(groups.find(tool), tool.size(), "tip_link: " + side + "_wrist_roll_link");
  }
  const fs::path file = fs::temp_directory_path() / ("regrip_flange_groups_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << groups;
  const auto flange = robot::RobotModel::load(test::repoData() / "robots" / "pr2_arms" / "pr2_arms.urdf", file);
  AntipodalParams p;
  p.count = 4;
  p.max_samples = 60;
  int calls = 0;
  p.progress_every = 20;
  p.progress = [&](const AntipodalResult& so_far) {
    ++calls;
    EXPECT_EQ(so_far.samples % 20, 0);
  };
  const AntipodalResult r = sampleAntipodalGrasps(*flange, geometry::boxMesh(Eigen::Vector3d::Constant(0.03)), "box", p);
  EXPECT_TRUE(r.set.grasps.empty());
  EXPECT_EQ(r.status, AntipodalResult::Status::kFewer);
  EXPECT_EQ(calls, 2);  // at 20 and 40 samples
  EXPECT_GT(r.touch_refused, 0);
  const NoGraspReason why = whyNoGrasp(r, p);
  EXPECT_EQ(why.field, "arms[0].tip_link");
  EXPECT_NE(why.what.find("tool frame"), std::string::npos) << why.what;
  // With the tool frame, the same samples find grasps: nothing to explain.
  EXPECT_EQ(whyNoGrasp(sampleAntipodalGrasps(model(), geometry::boxMesh(Eigen::Vector3d::Constant(0.03)), "box", p), p)
                .field,
            "");
  fs::remove(file);
}

TEST(Antipodal, ATimeBudgetStopsTheSampling) {
  AntipodalParams p;
  p.count = 1000;  // more than the cube has
  p.time_budget_s = 1e-9;
  const AntipodalResult r = sampleAntipodalGrasps(model(), geometry::boxMesh(Eigen::Vector3d::Constant(0.03)), "box", p);
  EXPECT_EQ(r.status, AntipodalResult::Status::kTimeBudget);
  EXPECT_LT(r.samples, 2);
}

TEST(Antipodal, BadParametersAndOpenMeshesAreInputErrors) {
  AntipodalParams p;
  p.count = 0;
  const geometry::Mesh cube = geometry::boxMesh(Eigen::Vector3d::Constant(0.03));
  try {
    (void)sampleAntipodalGrasps(model(), cube, "box", p);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "count");
  }
  geometry::Mesh open = cube;
  open.triangles.pop_back();
  try {
    (void)sampleAntipodalGrasps(model(), open, "box", {});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "object");
  }
}

}  // namespace
}  // namespace regrip::grasps
