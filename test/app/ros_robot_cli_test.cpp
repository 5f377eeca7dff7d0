// A robot as MoveIt users bring it (issue 11, "Done when"; docs/robot.md): the mesh
// twin of pr2_arms laid out as a ROS description package whose package.xml name
// (regrip_pr2_twin_description) is not its folder's (pr2_twin), with STL collision
// meshes, an SRDF written by `regrip robot setup`, and a prismatic torso lift held at
// 0.15 m by its groups file. The robot file names every file by package:// only, so
// the package is found through ROS_PACKAGE_PATH (or --package-path) or not at all.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/cli_run.hpp"

namespace {

namespace fs = std::filesystem;

fs::path robotData() { return fs::path(REGRIP_TEST_DATA) / "robot"; }
std::string robotFile() { return (robotData() / "pr2_twin_ros.yaml").string(); }

class RosRobotCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = regrip::test::scratchDir("ros_robot"); }
  void TearDown() override { fs::remove_all(dir_); }
  // The environment of a shell with or without the workspace on ROS_PACKAGE_PATH.
  static regrip::test::CliRun run(const std::string& ros_package_path, const std::string& args) {
    const std::string env = ros_package_path.empty() ? "env -u ROS_PACKAGE_PATH -u AMENT_PREFIX_PATH "
                                                     : "env -u AMENT_PREFIX_PATH ROS_PACKAGE_PATH=" + ros_package_path;
    return regrip::test::runCommand(env + " " + std::string(REGRIP_BINARY) + " " + args + " 2>&1");
  }
  fs::path dir_;
};

TEST_F(RosRobotCli, WithoutTheWorkspaceOnAnySearchPathThePackageIsNotFound) {
  const auto r = run("", "grasps check --robot " + robotFile());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("regrip_pr2_twin_description"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ROS_PACKAGE_PATH"), std::string::npos) << r.out;
}

TEST_F(RosRobotCli, GraspsCheckAndZonesBuildRunThroughRosPackagePath) {
  // ROS_PACKAGE_PATH holds a directory two levels above the package, with other
  // packages beside it: found by crawling, by its package.xml name.
  const std::string root = fs::path(REGRIP_TEST_DATA).string();
  const auto check = run(root, "grasps check --robot " + robotFile());
  ASSERT_EQ(check.status, 0) << check.out;
  // The URDF's 30 links; 16 variables: 7 + 7 arm joints and one finger joint a gripper
  // (the other finger mimics it). The prismatic torso lift is held: no variable.
  EXPECT_NE(check.out.find("robot 'pr2_arms' (30 links, 16 joints, 2 arms)"), std::string::npos) << check.out;
  EXPECT_NE(check.out.find("touch check"), std::string::npos) << check.out;

  // --package-path instead of the environment finds the same package.
  const auto by_option = run("", "grasps check --robot " + robotFile() + " --package-path " + root);
  EXPECT_EQ(by_option.status, 0) << by_option.out;

  const std::string store = (dir_ / "twin.db").string();
  ASSERT_EQ(run(root, "roadmap build --store " + store).status, 0);
  const auto zones = run(root, "zones build --store " + store + " --robot " + robotFile() + " --threads 2");
  ASSERT_EQ(zones.status, 0) << zones.out;
  // Every (vertex, arm, grasp) record: 34 vertices x 2 arms x 24 grasps.
  EXPECT_NE(zones.out.find("1632 (vertex, arm, grasp) records"), std::string::npos) << zones.out;
}

}  // namespace
