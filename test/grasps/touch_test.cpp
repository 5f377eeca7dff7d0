// The touch check (grasps/touch.hpp; docs/robot.md, "The touch check"). Expected
// values from the geometry: the bundled gripper's finger pads are boxes whose inner
// faces lie at +-opening/2 across the tool frame, 20 mm wide and reaching from 50 mm
// behind the tool origin to 15 mm beyond it (data/robots/pr2_arms/pr2_arms.urdf).
#include "regrip/grasps/touch.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <tuple>

#include "fixture.hpp"
#include "regrip/core/error.hpp"
#include "regrip/geometry/shapes.hpp"

namespace regrip::grasps {
namespace {

namespace fs = std::filesystem;

/// The bundled ring with other radii (the gap and segment counts of scene.yaml).
geometry::Shape ring(double major, double minor) {
  geometry::TorusArcParams p;
  p.major_radius = major;
  p.minor_radius = minor;
  p.gap_angle = geometry::gapAngleForWidth(major, minor, 0.006);
  return geometry::Shape::fromMesh(geometry::torusArc(p));
}

InputError refusal(const GraspSet& set, const geometry::Shape& object) {
  const auto& model = *test::Bundled::get().robot.model;
  try {
    requireTouch(checkTouch(set, model, object), set, model);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "the set was accepted";
  return InputError("", "", "");
}

TEST(Touch, TheBundledSetTouchesTheRingWithFlatPadsSinkingOnlyOnTheInnerSide) {
  const auto& b = test::Bundled::get();
  const TouchReport r = checkTouch(b.robot.grasps, *b.robot.model, b.puzzle.scene.movable.shape);
  ASSERT_EQ(r.checks.size(), 48u);  // 24 grasps x 2 arms
  EXPECT_EQ(r.failures(), 0);
  // The 16-sided tube has vertices at its top, bottom, inner and outer lines, and
  // the pads at +-4 mm lie on them: no gap beyond the ring's chords (0.03 mm).
  EXPECT_LT(r.maxGap(), 0.0001);
  for (const auto& c : r.checks) {
    const std::string& id = b.robot.grasps.grasps[c.grasp].id;
    if (id.rfind("aligned", 0) == 0) {
      // Pads on the tube's flat top and bottom lines: nothing sinks.
      EXPECT_LT(c.touch.max_depth, 0.0001) << id;
    } else {
      // The inner pad, 20 mm wide, on the inner surface of radius 46 mm: its corners
      // sink by the sagitta 46 - sqrt(46^2 - 10^2) = 1.10 mm (less where the ring's
      // 96 chords lie inside its circle, at most 0.03 mm).
      const double sagitta = 46e-3 - std::sqrt(46e-3 * 46e-3 - 1e-4);
      EXPECT_NEAR(c.touch.max_depth, sagitta, 5e-5) << id;
    }
  }
  // PuzzleRobot keeps the report it loaded with.
  EXPECT_EQ(b.robot.touch.checks.size(), 48u);
}

TEST(Touch, TheRingSetIsRefusedOnA6CmRingNamingTheGraspAndTheGap) {
  // Side grasps close radially at 50 +- 4 mm: on a ring of radius 60 mm the inner
  // pad (its face at 46 mm, 20 mm wide) is 56 - sqrt(46^2 + 10^2) = 8.9 mm from the
  // tube's inner circle (radius 56 mm) at its corners, and the outer pad (54 to 64 mm)
  // lies in the tube: it must open by 10 mm to leave it. The aligned grasps close across the ring's
  // plane and still touch: the first refused is side_025, grasps[12].
  const GraspSet& set = test::Bundled::get().robot.grasps;
  const InputError e = refusal(set, ring(0.06, 0.004));
  EXPECT_EQ(e.file(), set.file.string());
  EXPECT_EQ(e.field(), "grasps[12]");
  EXPECT_NE(e.message().find("'side_025'"), std::string::npos) << e.message();
  EXPECT_NE(e.message().find("is 8.9 mm from the object"), std::string::npos) << e.message();
  EXPECT_NE(e.message().find("sinks 10.0 mm"), std::string::npos) << e.message();
}

TEST(Touch, AThinnerTubeLeavesAGapAndAThickerOneSinksTheFingers) {
  const GraspSet& set = test::Bundled::get().robot.grasps;
  // 3 mm tube, pads at +-4 mm: 1 mm off its top and bottom lines.
  InputError e = refusal(set, ring(0.05, 0.003));
  EXPECT_EQ(e.field(), "grasps[0]");
  EXPECT_NE(e.message().find("'aligned_025'"), std::string::npos) << e.message();
  EXPECT_NE(e.message().find("is 1.0 mm from the object (at most 0.5 mm)"), std::string::npos) << e.message();
  // 6.5 mm tube: its top line is 2.5 mm inside each pad.
  e = refusal(set, ring(0.05, 0.0065));
  EXPECT_EQ(e.field(), "grasps[0]");
  EXPECT_NE(e.message().find("sinks 2.5 mm into the object (at most 1.5 mm)"), std::string::npos) << e.message();
  // 4.3 mm: the aligned pads 0.3 mm deep, the side grasps' inner corners 0.3 mm more
  // than their sagitta on the inner radius 45.7 mm (1.11 mm): within 1.5 mm.
  const auto& model = *test::Bundled::get().robot.model;
  EXPECT_EQ(checkTouch(set, model, ring(0.05, 0.0043)).failures(), 0);
  // A set may widen its tolerance (grasps.yaml's touch:): the 3 mm tube then fits.
  GraspSet loose = set;
  loose.touch.max_gap = 0.0011;
  EXPECT_EQ(checkTouch(loose, model, ring(0.05, 0.003)).failures(), 0);
}

TEST(Touch, AFingerWhollyInsideTheObjectIsSunkThoughItCrossesNoTriangle) {
  const auto& model = *test::Bundled::get().robot.model;
  // A 1 m cube around the whole gripper: no finger crosses its surface.
  const geometry::Shape cube = geometry::Shape::fromMesh(geometry::boxMesh(Eigen::Vector3d::Constant(1.0)));
  const collision::CollisionShape shape(cube);
  const GraspTouch in = touchAt(model, 0, shape, cube.mesh.get(), Configuration::identity(), 0.01, {});
  EXPECT_EQ(in.status, GraspTouch::Status::kSunk);
  for (const auto& l : in.links) EXPECT_TRUE(l.inside);
  // The fingertips are 0.4 m or more from the faces: that is the depth reported.
  EXPECT_GT(in.max_depth, 0.4);
  // Without the mesh there is no inside test: only the distance to the faces.
  const GraspTouch blind = touchAt(model, 0, shape, nullptr, Configuration::identity(), 0.01, {});
  EXPECT_EQ(blind.status, GraspTouch::Status::kGap);
}

TEST(Touch, ThePalmMustBeClearOfTheObject) {
  const auto& model = *test::Bundled::get().robot.model;
  // A 3 cm cube pinched on its y faces, the tool origin 10 mm beyond its centre
  // along the approach: the palm's front face (45 mm behind the tool) reaches
  // 35 mm behind the centre, clear of the cube's back face at -15 mm; 40 mm beyond,
  // the palm's face is 5 mm behind the centre, inside the cube.
  const geometry::Shape cube = geometry::Shape::box(Eigen::Vector3d::Constant(0.03));
  const collision::CollisionShape shape(cube);
  const GraspTouch clear =
      touchAt(model, 0, shape, cube.mesh.get(),
              Configuration(Eigen::Vector3d(0.01, 0, 0), Eigen::Quaterniond::Identity()), 0.03, {});
  EXPECT_TRUE(clear.ok()) << clear.describe(model, {});
  const GraspTouch hit = touchAt(model, 0, shape, cube.mesh.get(),
                                 Configuration(Eigen::Vector3d(0.04, 0, 0), Eigen::Quaterniond::Identity()), 0.03, {});
  EXPECT_EQ(hit.status, GraspTouch::Status::kCollision);
  EXPECT_NE(hit.describe(model, {}).find("l_gripper_palm_link overlaps"), std::string::npos) << hit.describe(model, {});
}

class TouchFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("regrip_touch_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* f : {"scene.yaml", "problems.yaml", "robot.yaml", "grasps.yaml"})
      fs::copy_file(test::repoData() / "puzzles" / "ring_card" / f, dir_ / f);
    // robot.yaml names the robot alone: found in the bundled robots (docs/robot.md, "Finding the robot").
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// Runs regrip with `args`; its exit status and output.
  std::pair<int, std::string> run(const std::string& args) {
    const fs::path out = dir_ / "out.txt";
    const int rc = std::system((std::string(REGRIP_BINARY) + " " + args + " > " + out.string() + " 2>&1").c_str());
    std::ifstream in(out);
    return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, std::string((std::istreambuf_iterator<char>(in)), {})};
  }
  void replace(const std::string& file, const std::string& from, const std::string& to) {
    std::ifstream in(dir_ / file);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    in.close();
    ASSERT_NE(text.find(from), std::string::npos) << from;
    for (std::size_t p = 0; (p = text.find(from, p)) != std::string::npos; p += to.size())
      text.replace(p, from.size(), to);
    std::ofstream(dir_ / file) << text;
  }
  fs::path dir_;
};

TEST_F(TouchFiles, ThePuzzleWithABiggerRingRefusesItsGraspSetAtLoad) {
  replace("scene.yaml", "major_radius: 0.05", "major_radius: 0.06");
  try {
    (void)loadPuzzleRobot(scene::loadPuzzle(dir_));
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(fs::path(e.file()).filename(), "grasps.yaml");
    EXPECT_EQ(e.field(), "grasps[12]");
    EXPECT_NE(e.message().find("side_025"), std::string::npos) << e.message();
  }
  // The tolerance in the file: loose enough, the same set loads.
  replace("grasps.yaml", "object: ring\n", "object: ring\ntouch: {max_gap: 0.02, max_depth: 0.02}\n");
  EXPECT_NO_THROW((void)loadPuzzleRobot(scene::loadPuzzle(dir_)));
}

TEST_F(TouchFiles, TheCliPrintsTheCheckAndRefusesASetThatDoesNotFitWithStatus2) {
  auto [rc, out] = run("grasps check --puzzle " + dir_.string());
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("touch check: 48 grasp-arm pairs touching the ring"), std::string::npos) << out;
  // grasps generate writes a set that loads (the puzzle's own set is not read).
  const fs::path g = dir_ / "generated.yaml";
  std::tie(rc, out) = run("grasps generate --puzzle " + dir_.string() + " --count 6 -o " + g.string());
  EXPECT_EQ(rc, 0) << out;
  PuzzleRobot robot = test::Bundled::get().robot;
  EXPECT_NO_THROW(useGraspSet(robot, test::Bundled::get().puzzle, g));
  EXPECT_EQ(robot.grasps.grasps.size(), 6u);
  replace("scene.yaml", "major_radius: 0.05", "major_radius: 0.06");
  std::tie(rc, out) = run("grasps check --puzzle " + dir_.string());
  EXPECT_EQ(rc, 2) << out;
  EXPECT_NE(out.find("side_025"), std::string::npos) << out;
  std::tie(rc, out) = run("grasps generate --puzzle " + dir_.string() + " --object nothing -o " + g.string());
  EXPECT_EQ(rc, 2) << out;
  EXPECT_NE(out.find("--object"), std::string::npos) << out;
}

TEST_F(TouchFiles, ANegativeToleranceIsAnError) {
  replace("grasps.yaml", "object: ring\n", "object: ring\ntouch: {max_depth: -0.001}\n");
  try {
    (void)loadGraspSet(dir_ / "grasps.yaml");
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "touch.max_depth");
  }
}

TEST_F(TouchFiles, WriteGraspSetKeepsAToleranceThatIsNotTheDefault) {
  GraspSet set = loadGraspSet(dir_ / "grasps.yaml");
  set.touch.max_gap = 0.001;
  writeGraspSet(set, dir_ / "out.yaml");
  EXPECT_EQ(loadGraspSet(dir_ / "out.yaml").touch, set.touch);
}

}  // namespace
}  // namespace regrip::grasps
