// A puzzle directory copied elsewhere still runs (docs/robot.md, "Finding the
// robot"): `grasps check` on a copy finds the robot by name, `--robot FILE`
// overrides robot.yaml, and a robot found nowhere is exit 2 with every place
// searched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/cli_run.hpp"
#include "regrip/scene/scene.hpp"

namespace {

namespace fs = std::filesystem;

class PortablePuzzleCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = regrip::test::scratchDir("portable");
    puzzle_ = dir_ / "copies" / "ring_card";  // its ../../robots does not exist
    fs::create_directories(puzzle_.parent_path());
    fs::copy(regrip::scene::bundledPuzzleDir(), puzzle_, fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }
  regrip::test::CliRun run(const std::string& env, const std::string& args) const {
    return regrip::test::runCommand("env -u REGRIP_ROBOT_PATH -u REGRIP_DATA_DIR " + env + " " +
                                    std::string(REGRIP_BINARY) + " " + args + " 2>&1");
  }
  fs::path dir_, puzzle_;
};

TEST_F(PortablePuzzleCli, GraspsCheckOnACopyFindsTheRobotByName) {
  const auto r = run("", "grasps check --puzzle " + puzzle_.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("pr2_arms"), std::string::npos) << r.out;
}

TEST_F(PortablePuzzleCli, RobotNotFoundIsExitTwoListingWhereItLooked) {
  const auto r =
      run("REGRIP_ROBOT_PATH=" + (dir_ / "my_robots").string() + " REGRIP_DATA_DIR=" + (dir_ / "none").string(),
          "grasps check --puzzle " + puzzle_.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("robot 'pr2_arms' not found"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find((dir_ / "my_robots").string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find((dir_ / "none" / "robots").string()), std::string::npos) << r.out;

  // --robot FILE overrides robot.yaml: one naming the URDF by path runs.
  const fs::path robots = regrip::scene::bundledPuzzleDir() / ".." / ".." / "robots" / "pr2_arms";
  std::ofstream(dir_ / "mine.yaml") << "format: regrip-robot/1\nrobot: pr2_arms\nurdf: "
                                    << fs::absolute(robots / "pr2_arms.urdf").string()
                                    << "\nbase_pose: {p: [0.0, 0.55, -0.69], rpy: [0.0, 0.0, -1.5707963267948966]}\n";
  const auto o = run("REGRIP_DATA_DIR=" + (dir_ / "none").string(),
                     "grasps check --puzzle " + puzzle_.string() + " --robot " + (dir_ / "mine.yaml").string());
  EXPECT_EQ(o.status, 0) << o.out;
}

}  // namespace
