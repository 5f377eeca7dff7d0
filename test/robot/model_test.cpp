// Loading: the PR2-class robot, a ROS-style URDF with package:// meshes, and the
// error paths (InputError naming the file and field; exit status 2 from the CLI).
#include "regrip/robot/model.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "regrip/core/error.hpp"
#include "regrip/robot/collision.hpp"
#include "regrip/robot/workspace.hpp"
#include "test_util.hpp"

namespace regrip::robot {
namespace {

namespace fs = std::filesystem;

TEST(Model, Pr2ArmsHaveThePr2KinematicsAndLimits) {
  const auto m = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
  EXPECT_EQ(m->name(), "pr2_arms");
  ASSERT_EQ(m->arms().size(), 2u);
  EXPECT_EQ(m->arm(0).name, "left");
  EXPECT_EQ(m->arm(1).name, "right");
  // 2 x 7 arm joints + 2 gripper joints (the second finger of each mimics the first).
  EXPECT_EQ(m->variableCount(), 16);
  const auto& l = m->arm(0).chain;
  EXPECT_EQ(l.joint(0).name, "l_shoulder_pan_joint");
  EXPECT_NEAR(l.lower()[0], -0.714602, 1e-9);
  EXPECT_NEAR(l.upper()[0], 2.285398, 1e-9);
  EXPECT_NEAR(l.upper()[3], 0.0, 1e-12);  // elbow flex: straight is the limit
  EXPECT_TRUE(l.joint(4).continuous);
  EXPECT_TRUE(l.joint(6).continuous);
  EXPECT_NEAR(m->arm(1).chain.lower()[0], -2.285398, 1e-9);
  // The tool frame between the fingertips, 0.18 m beyond the wrist roll axis.
  EXPECT_NEAR(l.pose(ArmVector::Zero()).p.x(), 0.1 + 0.4 + 0.321 + 0.18, 1e-12);
  EXPECT_NEAR(m->arm(0).max_opening, 0.09, 1e-12);
  EXPECT_EQ(m->arm(0).touch_links.size(), 2u);
}

TEST(Model, AllowedCollisionsAreDerivedAndDocumentedByReason) {
  const auto m = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
  const int upper = m->linkIndex("l_upper_arm_link"), elbow = m->linkIndex("l_elbow_flex_link");
  const int forearm = m->linkIndex("l_forearm_link"), r_upper = m->linkIndex("r_upper_arm_link");
  const int torso = m->linkIndex("torso_lift_link"), base = m->linkIndex("base_link");
  const int palm = m->linkIndex("l_gripper_palm_link");
  EXPECT_TRUE(m->isAllowed(upper, elbow));     // adjacent
  EXPECT_TRUE(m->isAllowed(torso, base));      // rigid
  EXPECT_FALSE(m->isAllowed(upper, forearm));  // two joints apart: checked
  EXPECT_FALSE(m->isAllowed(upper, r_upper));  // the other arm: checked
  EXPECT_FALSE(m->isAllowed(palm, torso));
  bool explicit_reason = false;
  for (const auto& a : m->allowedCollisions()) {
    EXPECT_LT(a.a, a.b);
    EXPECT_FALSE(a.reason.empty());
    explicit_reason |= a.reason.find("fingers") != std::string::npos;
  }
  EXPECT_TRUE(explicit_reason);
  for (const auto& [a, b] : m->selfCollisionPairs()) EXPECT_FALSE(m->isAllowed(a, b));
}

TEST(Model, HomeIsFreeAndFoldedArmsCollide) {
  const auto m = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
  collision::CollisionWorld empty(Metric(0.05), 0.001);
  const RobotCollisionChecker checker(m, empty);
  Workspace ws(*m);
  updateKinematics(*m, Configuration::identity(), ws);
  EXPECT_TRUE(checker.check(ws).free) << checker.check(ws).str();
  // Both arms swung inwards in front of the torso, hands meeting in the middle.
  ArmVector l = ArmVector::Zero(), r = ArmVector::Zero();
  l << -0.7, 0.3, 0, -1.2, 0, -0.3, 0;
  r << 0.7, 0.3, 0, -1.2, 0, -0.3, 0;
  setArm(*m, 0, l, ws);
  setArm(*m, 1, r, ws);
  updateKinematics(*m, Configuration::identity(), ws);
  const auto c = checker.check(ws);
  EXPECT_FALSE(c.free);
  EXPECT_TRUE(c.a.rfind("l_", 0) == 0 || c.b.rfind("r_", 0) == 0) << c.str();
}

TEST(Model, RosStyleUrdfWithPackageMeshesLoads) {
  LoadOptions opts;
  opts.package_path = {test::testData() / "robot" / "ros_pkg"};
  const auto m = RobotModel::load(test::testArmUrdf(), test::testArmGroups(), opts);
  EXPECT_EQ(m->name(), "test_arm");
  const Link& l2 = m->links()[m->linkIndex("link2")];
  const Link& l3 = m->links()[m->linkIndex("link3")];
  ASSERT_EQ(l2.collision.size(), 1u);
  ASSERT_EQ(l3.collision.size(), 1u);
  EXPECT_EQ(l2.collision[0].kind, CollisionPrimitive::Kind::kMesh);
  EXPECT_EQ(l2.collision[0].mesh->triangleCount(), 6u);
  // scale="1 1 1.5" stretches the 0.2 m pyramid to 0.3 m along its axis.
  EXPECT_NEAR(l2.collision[0].mesh->bounds().second.z(), 0.3, 1e-6);
  EXPECT_NEAR(l3.collision[0].mesh->bounds().second.z(), 0.2, 1e-6);
  // Without a package path, the URDF's ancestor directory named like the package is used.
  const auto m2 = RobotModel::load(test::testArmUrdf(), test::testArmGroups());
  EXPECT_EQ(m2->links().size(), m->links().size());
}

template <typename F>
InputError expectInputError(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", "", "");
}

TEST(Model, MalformedInputNamesTheFileAndTheField) {
  const fs::path bad = test::testData() / "robot" / "bad";
  auto e = expectInputError([&] { (void)RobotModel::load(bad / "not_xml.urdf"); });
  EXPECT_NE(std::string(e.what()).find("not_xml.urdf"), std::string::npos);
  EXPECT_EQ(e.field(), "robot");
  e = expectInputError([&] { (void)RobotModel::load(bad / "floating_joint.urdf"); });
  EXPECT_EQ(e.field(), "joint 'free'.type");
  e = expectInputError([&] { (void)RobotModel::load(bad / "missing_mesh.urdf"); });
  EXPECT_EQ(e.field(), "link 'a'.collision.mesh.filename");
  EXPECT_NE(e.message().find("no_such_package"), std::string::npos);
  e = expectInputError([&] { (void)RobotModel::load(bad / "no_such_file.urdf"); });
  EXPECT_NE(e.message().find("not found"), std::string::npos);
  e = expectInputError([&] { (void)RobotModel::load(test::testArmUrdf(), bad / "groups_unknown_link.yaml"); });
  EXPECT_EQ(e.field(), "arms[0].tip_link");
  EXPECT_NE(std::string(e.what()).find("groups_unknown_link.yaml"), std::string::npos);
  e = expectInputError([&] { (void)RobotModel::load(test::testArmUrdf(), bad / "groups_unknown_key.yaml"); });
  EXPECT_EQ(e.field(), "arms[0].tip_lnk");
  // A xacro template is refused with the command that expands it.
  e = expectInputError([&] { (void)RobotModel::load(bad / "two_arms.urdf.xacro"); });
  EXPECT_EQ(e.field(), "robot");
  EXPECT_NE(e.message().find("xacro " + (bad / "two_arms.urdf.xacro").string() + " > two_arms.urdf"), std::string::npos)
      << e.message();
  e = expectInputError([&] { (void)RobotModel::load(bad / "two_arms_unexpanded.urdf"); });
  EXPECT_NE(e.message().find("xacro"), std::string::npos) << e.message();
  // An expanded URDF that still declares xmlns:xacro, as the real PR2's does, loads.
  EXPECT_NO_THROW((void)RobotModel::load(test::repoData() / "robots" / "pr2" / "pr2_description" / "urdf" / "robot.xml",
                                         {}, [] {
                                           LoadOptions o;
                                           o.check_home = false;
                                           return o;
                                         }()));
}

TEST(Model, AJointLimitsFileOverridesTheUrdfAndTheRestGetNamedDefaults) {
  // Without a file: the roll joints (continuous, no URDF <limit>) get the default
  // speed, every joint the default acceleration, and the model names them.
  const auto plain = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
  const auto& d = plain->defaultedLimits();
  EXPECT_EQ(d.velocity, (std::vector<std::string>{"l_forearm_roll_joint", "l_wrist_roll_joint",
                                                   "r_forearm_roll_joint", "r_wrist_roll_joint"}));
  EXPECT_EQ(plain->joints()[plain->jointIndex("l_wrist_roll_joint")].velocity, LoadOptions{}.default_velocity);
  EXPECT_EQ(plain->joints()[plain->jointIndex("l_elbow_flex_joint")].acceleration, LoadOptions{}.default_acceleration);
  // A file in MoveIt's format: its limits win over the URDF's, only where has_* is true.
  const fs::path dir = fs::temp_directory_path() / ("regrip_limits_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path f = dir / "joint_limits.yaml";
  std::ofstream(f) << "joint_limits:\n"
                      "  l_wrist_roll_joint: {has_velocity_limits: true, max_velocity: 3.6}\n"
                      "  l_shoulder_pan_joint: {has_velocity_limits: false, max_velocity: 9.0,"
                      " has_acceleration_limits: true, max_acceleration: 5.0}\n";
  LoadOptions o;
  o.joint_limits_file = f;
  const auto m = RobotModel::load(test::pr2Urdf(), test::pr2Groups(), o);
  EXPECT_EQ(m->joints()[m->jointIndex("l_wrist_roll_joint")].velocity, 3.6);
  EXPECT_EQ(m->joints()[m->jointIndex("l_shoulder_pan_joint")].velocity, 3.48);  // has_velocity_limits: false
  EXPECT_EQ(m->joints()[m->jointIndex("l_shoulder_pan_joint")].acceleration, 5.0);
  EXPECT_EQ(m->defaultedLimits().velocity.size(), 3u);
  // Bad input names the file and the field.
  auto error = [&](const std::string& text) {
    std::ofstream(f) << text;
    try {
      (void)RobotModel::load(test::pr2Urdf(), test::pr2Groups(), o);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), f.string());
      return e.field();
    }
    ADD_FAILURE() << "no error for: " << text;
    return std::string();
  };
  EXPECT_EQ(error("joint_limits:\n  nope_joint: {has_velocity_limits: true, max_velocity: 1}\n"),
            "joint_limits.nope_joint");
  EXPECT_EQ(error("joint_limits:\n  l_wrist_roll_joint: {has_velocity_limits: true, max_velocity: -1}\n"),
            "joint_limits.l_wrist_roll_joint.max_velocity");
  EXPECT_EQ(error("joint_limits:\n  l_wrist_roll_joint: {has_velocity_limits: maybe, max_velocity: 1}\n"),
            "joint_limits.l_wrist_roll_joint.has_velocity_limits");
  fs::remove_all(dir);
}

// A copy of the bundled puzzle whose robot (or grasp set) is broken: the CLI must
// exit with status 2 and name the file.
class BrokenPuzzle : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("regrip_broken_puzzle_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* f : {"scene.yaml", "problems.yaml", "grasps.yaml"})
      fs::copy_file(test::repoData() / "puzzles" / "ring_card" / f, dir_ / f);
    fs::copy_file(test::repoData() / "robots" / "pr2_arms" / "groups.yaml", dir_ / "groups.yaml");
  }
  void TearDown() override { fs::remove_all(dir_); }
  int run(const std::string& args) {
    const std::string cmd = std::string(REGRIP_BINARY) + " " + args + " > " + (dir_ / "out.txt").string() + " 2>&1";
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
  std::string output() {
    std::ifstream in(dir_ / "out.txt");
    return {std::istreambuf_iterator<char>(in), {}};
  }
  void writeRobotYaml(const std::string& urdf) {
    std::ofstream(dir_ / "robot.yaml")
        << "format: regrip-robot/1\nrobot: pr2_arms\nurdf: " << urdf
        << "\ngroups: groups.yaml\nbase_pose: {p: [0, 0.55, -0.69], rpy: [0, 0, -1.5707963]}\n";
  }
  fs::path dir_;
};

TEST_F(BrokenPuzzle, MalformedUrdfExitsWithStatus2) {
  std::ofstream(dir_ / "pr2_arms.urdf") << "<robot name=\"pr2_arms\"><link name=\"a\"></robot>";
  writeRobotYaml("pr2_arms.urdf");
  EXPECT_EQ(run("grasps check --puzzle " + dir_.string()), 2);
  EXPECT_NE(output().find("pr2_arms.urdf"), std::string::npos) << output();
}

TEST_F(BrokenPuzzle, MalformedGroupsFileExitsWithStatus2) {
  fs::copy_file(test::pr2Urdf(), dir_ / "pr2_arms.urdf");
  writeRobotYaml("pr2_arms.urdf");
  std::ofstream(dir_ / "groups.yaml")
      << "format: regrip-groups/1\narms:\n  - name: left\n    base_link: torso_lift_link\n"
         "    tip_link: l_gripper_tool_frame\n    home: [1, 2]\n";
  EXPECT_EQ(run("grasps check --puzzle " + dir_.string()), 2);
  EXPECT_NE(output().find("arms[0].home"), std::string::npos) << output();
}

}  // namespace
}  // namespace regrip::robot
