// regrip robot setup: writes an SRDF that loads back (robot.yaml `srdf:`), exit
// statuses 0 / 1 (pairs colliding at home) / 2 (bad input). Fixture:
// test/data/robot/torso/ (docs/robot.md, "robot setup").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/cli_run.hpp"
#include "regrip/robot/model.hpp"
#include "regrip/robot/srdf.hpp"

namespace {

namespace fs = std::filesystem;

regrip::test::CliRun run(const std::string& args) {
  return regrip::test::runCommand(std::string(REGRIP_BINARY) + " " + args + " 2>&1");
}

fs::path torsoDir() { return fs::path(REGRIP_TEST_DATA) / "robot" / "torso"; }

class RobotSetupCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = regrip::test::scratchDir("robot_setup"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RobotSetupCli, WritesAnSrdfThatLoadsBack) {
  const fs::path out = dir_ / "torso.srdf";
  const auto r = run("robot setup --urdf " + (torsoDir() / "torso_arms.urdf").string() + " --groups " +
                     (torsoDir() / "groups.yaml").string() + " --samples 1000 -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("Adjacent 9"), std::string::npos) << r.out;
  const regrip::robot::Srdf s = regrip::robot::readSrdf(out);
  EXPECT_EQ(s.robot, "torso_arms");
  ASSERT_NE(s.group("left"), nullptr);
  EXPECT_EQ(s.group("left")->chains.at(0).first, "torso_link");
  // Passed back through a robot file, it is the robot's list.
  std::ofstream(dir_ / "robot.yaml") << "format: regrip-robot/1\nrobot: torso_arms\nurdf: "
                                     << (torsoDir() / "torso_arms.urdf").string()
                                     << "\ngroups: " << (torsoDir() / "groups.yaml").string()
                                     << "\nsrdf: torso.srdf\nbase_pose: {p: [0, 0, 0]}\n";
  const auto again = run("robot setup --robot " + (dir_ / "robot.yaml").string() + " --samples 1000 -o " +
                         (dir_ / "again.srdf").string());
  ASSERT_EQ(again.status, 0) << again.out;
  // Same seed and samples: the same file.
  std::ifstream a(out), b(dir_ / "again.srdf");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
}

TEST_F(RobotSetupCli, HomeCollisionsExitWithStatus1AndBadInputWith2) {
  // A home where the upper arms cross (both pointing inwards, 1.2 rad): setup writes the SRDF and
  // names the pair.
  std::ofstream(dir_ / "g.yaml") << "format: regrip-groups/1\nheld_joints: {torso_lift_joint: 0.15}\narms:\n"
                                    "  - {name: left, base_link: torso_link, tip_link: l_tool, home: [-1.2, 0]}\n"
                                    "  - {name: right, base_link: torso_link, tip_link: r_tool, home: [1.2, 0]}\n";
  const std::string urdf = (torsoDir() / "torso_arms.urdf").string();
  auto r = run("robot setup --urdf " + urdf + " --groups " + (dir_ / "g.yaml").string() + " --samples 0 -o " +
               (dir_ / "x.srdf").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("l_upper_link / r_upper_link"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir_ / "x.srdf"));
  r = run("robot setup --urdf " + urdf + " --samples 10 -o " + (dir_ / "y.srdf").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("samples"), std::string::npos) << r.out;
  r = run("robot setup --samples 0 -o " + (dir_ / "y.srdf").string());
  EXPECT_EQ(r.status, 2) << r.out;
  // robot.yaml's joint_limits is soft or hard.
  std::ofstream(dir_ / "robot.yaml") << "format: regrip-robot/1\nrobot: torso_arms\nurdf: " << urdf
                                     << "\ngroups: g.yaml\njoint_limits: firm\nbase_pose: {p: [0, 0, 0]}\n";
  r = run("robot setup --robot " + (dir_ / "robot.yaml").string() + " --samples 0 -o " + (dir_ / "z.srdf").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("joint_limits"), std::string::npos) << r.out;
}

}  // namespace
