// Finding a puzzle's robot (docs/robot.md, "Finding the robot"): by name on the
// robot search path (the robot file's ../../robots, REGRIP_ROBOT_PATH, the bundled
// robots) or by package:// in robot.yaml, so that a puzzle directory copied
// elsewhere still finds its robot; every failure lists where it looked.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <optional>

#include "fixture.hpp"
#include "regrip/core/error.hpp"
#include "regrip/grasps/setup.hpp"

namespace regrip::grasps {
namespace {

namespace fs = std::filesystem;
using test::repoData;
using ::testing::HasSubstr;

/// Sets (or unsets, for nullopt) an environment variable for a scope.
class EnvVar {
 public:
  EnvVar(const char* name, const std::optional<std::string>& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    value ? ::setenv(name, value->c_str(), 1) : ::unsetenv(name);
  }
  ~EnvVar() { old_ ? ::setenv(name_, old_->c_str(), 1) : ::unsetenv(name_); }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

class PuzzleRobotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // <tmp>/a/b/ring_card: its ../../robots is <tmp>/a/robots, made only by the tests that want it.
    root_ = fs::temp_directory_path() /
            ("regrip_portable_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(getpid()));
    fs::remove_all(root_);
    puzzle_dir_ = root_ / "a" / "b" / "ring_card";
    fs::create_directories(puzzle_dir_.parent_path());
    fs::copy(repoData() / "puzzles" / "ring_card", puzzle_dir_, fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path bundledUrdf() const { return repoData() / "robots" / "pr2_arms" / "pr2_arms.urdf"; }
  /// A copy of the bundled robot directory at `dir` (<dir>/pr2_arms.urdf, groups.yaml).
  void copyRobotTo(const fs::path& dir) const {
    fs::create_directories(dir);
    fs::copy(repoData() / "robots" / "pr2_arms", dir, fs::copy_options::recursive);
  }
  /// robot.yaml's placement with other lines instead of its robot lines.
  fs::path writeRobotFile(const std::string& name, const std::string& robot_lines) const {
    const fs::path f = puzzle_dir_ / name;
    std::ofstream(f) << "format: regrip-robot/1\nrobot: pr2_arms\n"
                     << robot_lines << "base_pose: {p: [0.0, 0.55, -0.69], rpy: [0.0, 0.0, -1.5707963267948966]}\n";
    return f;
  }
  /// The InputError message of loading the puzzle's robot from `file`.
  std::string loadError(const fs::path& file) const {
    const scene::Puzzle pz = scene::loadPuzzle(puzzle_dir_);
    try {
      (void)loadPuzzleRobot(pz, file);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return {};
  }

  fs::path root_, puzzle_dir_;
};

TEST_F(PuzzleRobotTest, CopiedPuzzleFindsTheBundledRobotByName) {
  const EnvVar no_path("REGRIP_ROBOT_PATH", std::nullopt), no_data("REGRIP_DATA_DIR", std::nullopt);
  ASSERT_FALSE(fs::exists(puzzle_dir_ / ".." / ".." / "robots"));  // the relative path of old is gone
  const scene::Puzzle pz = scene::loadPuzzle(puzzle_dir_);
  const PuzzleRobot r = loadPuzzleRobot(pz);
  EXPECT_EQ(r.model->name(), "pr2_arms");
  // The data directory compiled in: the repository's data/robots.
  EXPECT_TRUE(fs::equivalent(r.model->urdfFile(), bundledUrdf())) << r.model->urdfFile();
  EXPECT_TRUE(fs::equivalent(r.model->groupsFile(), repoData() / "robots" / "pr2_arms" / "groups.yaml"));
  EXPECT_EQ(r.grasps.grasps.size(), test::Bundled::get().robot.grasps.grasps.size());
}

TEST_F(PuzzleRobotTest, SearchPathOrderIsPuzzleSiblingThenEnvironmentThenBundled) {
  const EnvVar path("REGRIP_ROBOT_PATH", (root_ / "none").string() + "::" + (root_ / "env_robots").string());
  const auto dirs = robotSearchPath(puzzle_dir_);
  ASSERT_EQ(dirs.size(), 4u);  // the empty entry is skipped
  EXPECT_EQ(dirs[0], puzzle_dir_ / ".." / ".." / "robots");
  EXPECT_EQ(dirs[1], root_ / "none");
  EXPECT_EQ(dirs[2], root_ / "env_robots");
  EXPECT_EQ(dirs[3], bundledRobotsDir());

  // A robot in REGRIP_ROBOT_PATH wins over the bundled one...
  copyRobotTo(root_ / "env_robots" / "pr2_arms");
  const scene::Puzzle pz = scene::loadPuzzle(puzzle_dir_);
  EXPECT_TRUE(
      fs::equivalent(loadPuzzleRobot(pz).model->urdfFile(), root_ / "env_robots" / "pr2_arms" / "pr2_arms.urdf"));
  // ... and one beside the puzzle's parent's parent (data/puzzles/<p> beside data/robots) over both.
  copyRobotTo(root_ / "a" / "robots" / "pr2_arms");
  EXPECT_TRUE(
      fs::equivalent(loadPuzzleRobot(pz).model->urdfFile(), root_ / "a" / "robots" / "pr2_arms" / "pr2_arms.urdf"));
}

TEST_F(PuzzleRobotTest, RobotNotFoundListsEveryPlaceSearched) {
  const EnvVar path("REGRIP_ROBOT_PATH", (root_ / "env_robots").string());
  const EnvVar data("REGRIP_DATA_DIR", (root_ / "no_data").string());  // hides the bundled robot
  const std::string msg = loadError(puzzle_dir_ / "robot.yaml");
  EXPECT_THAT(msg, HasSubstr("robot 'pr2_arms' not found: no pr2_arms/pr2_arms.urdf in"));
  EXPECT_THAT(msg, HasSubstr((puzzle_dir_ / ".." / ".." / "robots").string()));
  EXPECT_THAT(msg, HasSubstr((root_ / "env_robots").string()));
  EXPECT_THAT(msg, HasSubstr((root_ / "no_data" / "robots").string()));
  EXPECT_THAT(msg, HasSubstr("robot.yaml"));  // the file, and its field
}

TEST_F(PuzzleRobotTest, PackageUriFindsTheRobotByItsPackageXmlName) {
  // A ROS package whose folder is not its name, in a workspace given by package_path.
  const fs::path pkg = root_ / "ws" / "src" / "pr2_arms_folder";
  copyRobotTo(pkg / "urdf");
  fs::create_directories(pkg / "config");
  fs::rename(pkg / "urdf" / "groups.yaml", pkg / "config" / "groups.yaml");
  std::ofstream(pkg / "package.xml") << "<package format=\"2\"><name>pr2_arms_description</name></package>\n";
  const EnvVar no_ros("ROS_PACKAGE_PATH", std::nullopt), no_ament("AMENT_PREFIX_PATH", std::nullopt);
  const fs::path file = writeRobotFile("robot_pkg.yaml",
                                       "urdf: package://pr2_arms_description/urdf/pr2_arms.urdf\n"
                                       "groups: package://pr2_arms_description/config/groups.yaml\n"
                                       "package_path: [../../../ws]\n");
  const scene::Puzzle pz = scene::loadPuzzle(puzzle_dir_);
  const PuzzleRobot r = loadPuzzleRobot(pz, file);  // --robot FILE overrides robot.yaml
  EXPECT_EQ(r.file, file);
  EXPECT_TRUE(fs::equivalent(r.model->urdfFile(), pkg / "urdf" / "pr2_arms.urdf"));
  EXPECT_TRUE(fs::equivalent(r.model->groupsFile(), pkg / "config" / "groups.yaml"));

  // The same package through ROS_PACKAGE_PATH instead of package_path.
  const EnvVar ros("ROS_PACKAGE_PATH", (root_ / "ws").string());
  const fs::path env_file = writeRobotFile("robot_env.yaml",
                                           "urdf: package://pr2_arms_description/urdf/pr2_arms.urdf\n"
                                           "groups: package://pr2_arms_description/config/groups.yaml\n");
  EXPECT_TRUE(fs::equivalent(loadPuzzleRobot(pz, env_file).model->urdfFile(), pkg / "urdf" / "pr2_arms.urdf"));
}

TEST_F(PuzzleRobotTest, PackageUriErrorsNameTheRootsSearched) {
  const EnvVar ros("ROS_PACKAGE_PATH", (root_ / "ros").string()), no_ament("AMENT_PREFIX_PATH", std::nullopt);
  fs::create_directories(root_ / "pkgs" / "other");
  const std::string missing =
      loadError(writeRobotFile("r1.yaml", "urdf: package://no_such_pkg/urdf/x.urdf\npackage_path: [../../../pkgs]\n"));
  EXPECT_THAT(missing, HasSubstr("package 'no_such_pkg'"));
  EXPECT_THAT(missing, HasSubstr("pkgs"));
  EXPECT_THAT(missing, HasSubstr((root_ / "ros").string()));
  EXPECT_THAT(missing, HasSubstr("urdf"));  // the field
  EXPECT_THAT(loadError(writeRobotFile("r2.yaml", "urdf: package://just_a_name\n")),
              HasSubstr("malformed package URI"));
  EXPECT_THAT(
      loadError(writeRobotFile("r3.yaml", "urdf: package://other/urdf/x.urdf\npackage_path: [../../../pkgs]\n")),
      HasSubstr("which has no urdf/x.urdf"));
}

}  // namespace
}  // namespace regrip::grasps
