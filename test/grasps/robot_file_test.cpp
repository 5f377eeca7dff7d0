// The robot file's package roots (docs/robot.md, "URDF support"): a URDF whose
// mesh is named package://PKG/... loads only when PKG is on a search root, and the
// roots given to loadPuzzleRobot (the CLI's --package-path) are searched.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "fixture.hpp"
#include "regrip/core/error.hpp"

namespace regrip::grasps {
namespace {

namespace fs = std::filesystem;
using test::repoData;

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A copy of the bundled robot whose base box is the tetrahedron of the test
/// package tetra_description (test/data/robot/ros_ws/src/tetra_folder: the folder's
/// name is not the package's), with a robot file placing it as robot.yaml does.
class PackageRobotFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("regrip_package_robot_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    const fs::path robots = repoData() / "robots" / "pr2_arms";
    std::string urdf = readText(robots / "pr2_arms.urdf");
    const std::regex base_box(R"(<box size="0.668 0.668 0.26"/>)");
    ASSERT_TRUE(std::regex_search(urdf, base_box));
    urdf = std::regex_replace(urdf, base_box, R"(<mesh filename="package://tetra_description/meshes/tetra.stl"/>)",
                              std::regex_constants::format_first_only);
    std::ofstream(dir_ / "pr2_arms.urdf") << urdf;
    std::ofstream(dir_ / "robot.yaml") << "format: regrip-robot/1\nrobot: pr2_arms\nurdf: pr2_arms.urdf\n"
                                       << "groups: " << (robots / "groups.yaml").string() << "\n"
                                       << "base_pose: {p: [0.0, 0.55, -0.69], rpy: [0.0, 0.0, -1.5707963267948966]}\n";
    // The environment must not find the package for us.
    ::unsetenv("ROS_PACKAGE_PATH");
    ::unsetenv("AMENT_PREFIX_PATH");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(PackageRobotFile, LoadsOnlyWithTheWorkspaceOnTheGivenPackagePath) {
  const scene::Puzzle puzzle = scene::loadPuzzle(repoData() / "puzzles" / "ring_card");
  try {
    (void)loadPuzzleRobot(puzzle, dir_ / "robot.yaml");
    ADD_FAILURE() << "loaded without a root holding tetra_description";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tetra_description"), std::string::npos) << e.what();
  }
  const fs::path workspace = fs::path(REGRIP_TEST_DATA) / "robot" / "ros_ws";
  const PuzzleRobot pr = loadPuzzleRobot(puzzle, dir_ / "robot.yaml", {workspace});
  const robot::Link& base = pr.model->links()[pr.model->linkIndex("base_link")];
  ASSERT_EQ(base.collision.size(), 1u);
  ASSERT_TRUE(base.collision[0].mesh);
  EXPECT_EQ(base.collision[0].mesh->triangleCount(), 4u);  // the tetrahedron's 4 faces, not the box's 12
}

}  // namespace
}  // namespace regrip::grasps

namespace regrip::grasps {
namespace {

// A puzzle is not tied to one robot (docs/robot.md, "Placements"): the bundled puzzle
// names pr2_arms, yet robot_pr2.yaml brings the real PR2 with its own grasp set.
TEST(AnotherRobot, LoadsOnThePuzzleWithItsOwnGraspSet) {
  const scene::Puzzle puzzle = scene::loadPuzzle(test::repoData() / "puzzles" / "ring_card");
  ASSERT_EQ(puzzle.scene.robot, "pr2_arms");
  const fs::path file = test::repoData() / "puzzles" / "ring_card" / "robot_pr2.yaml";
  const PuzzleRobot pr = loadPuzzleRobot(puzzle, file);
  EXPECT_EQ(pr.model->name(), "pr2");
  EXPECT_EQ(pr.grasps.file.filename(), "grasps_pr2.yaml");
  EXPECT_EQ(pr.default_grasps.filename(), "grasps_pr2.yaml");
  // Its side grasps sit 0.4 mm nearer the ring's centre than grasps.yaml's (49.6 mm).
  const GraspSet shared = loadGraspSet(puzzle.dir / "grasps.yaml");
  for (std::size_t i = 0; i < shared.grasps.size(); ++i) {
    const double r = pr.grasps.grasps[i].grasp_pose.p.head<2>().norm(), r0 = shared.grasps[i].grasp_pose.p.head<2>().norm();
    EXPECT_NEAR(r - r0, shared.grasps[i].id.rfind("side", 0) == 0 ? -0.0004 : 0.0, 2e-6) << shared.grasps[i].id;
  }
}

// The puzzle's own robot.yaml must still name scene.yaml's robot.
TEST(AnotherRobot, ThePuzzlesOwnRobotFileMustNameTheScenesRobot) {
  const fs::path dir = fs::temp_directory_path() / ("regrip_other_robot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path src = test::repoData() / "puzzles" / "ring_card";
  for (const char* f : {"scene.yaml", "problems.yaml", "grasps.yaml", "grasps_pr2.yaml"}) fs::copy_file(src / f, dir / f);
  std::string text = readText(src / "robot_pr2.yaml");
  text = std::regex_replace(text, std::regex(R"(\.\./\.\./robots)"), (test::repoData() / "robots").string());
  std::ofstream(dir / "robot.yaml") << text;
  const scene::Puzzle puzzle = scene::loadPuzzle(dir);
  try {
    (void)loadPuzzleRobot(puzzle);
    ADD_FAILURE() << "the puzzle's robot.yaml names pr2, its scene pr2_arms";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "robot");
    EXPECT_NE(e.message().find("pr2_arms"), std::string::npos) << e.message();
  }
  // Given as --robot, the same file loads.
  EXPECT_EQ(loadPuzzleRobot(puzzle, dir / "robot.yaml").model->name(), "pr2");
  // A grasp set that is not there, or a home_state without an SRDF: the field is named.
  for (const auto& [edit, field] : std::vector<std::pair<std::string, std::string>>{
           {std::regex_replace(text, std::regex("grasps: grasps_pr2.yaml"), "grasps: missing.yaml"), "grasps"},
           {text + "home_state: ready\n", "home_state"}}) {
    std::ofstream(dir / "edited.yaml") << edit;
    try {
      (void)loadPuzzleRobot(puzzle, dir / "edited.yaml");
      ADD_FAILURE() << "loaded with a bad " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace regrip::grasps
