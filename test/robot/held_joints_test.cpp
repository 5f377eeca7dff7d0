// Joints held at a value (groups file held_joints): fixed for FK and collision,
// and an arm may start above them (docs/robot.md, "Held joints"). Expected poses
// from the fixture's dimensions (test/data/robot/torso/torso_arms.urdf) by hand.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "regrip/core/error.hpp"
#include "regrip/robot/model.hpp"
#include "regrip/robot/workspace.hpp"
#include "test_util.hpp"

namespace regrip::robot {
namespace {

namespace fs = std::filesystem;

fs::path torsoDir() { return test::testData() / "robot" / "torso"; }

TEST(HeldJoints, TheTorsoLiftIsFixedAtItsValueAndTheArmsStartAboveIt) {
  const auto m = RobotModel::load(torsoDir() / "torso_arms.urdf", torsoDir() / "groups.yaml");
  // Variables: head pan and two joints per arm; the torso lift is no variable.
  EXPECT_EQ(m->variableCount(), 5);
  const Joint& lift = m->joints()[m->jointIndex("torso_lift_joint")];
  EXPECT_TRUE(lift.held);
  EXPECT_EQ(lift.type, JointType::kFixed);
  EXPECT_EQ(lift.held_type, JointType::kPrismatic);
  EXPECT_EQ(lift.variable, -1);
  EXPECT_DOUBLE_EQ(lift.held_value, 0.15);
  // The torso: 0.5 m of joint offset plus 0.15 m of lift above the root.
  const Eigen::VectorXd q = m->defaultVariables();
  const Configuration X_torso = m->linkPose(q, m->linkIndex("torso_link"));
  EXPECT_NEAR((X_torso.p - Eigen::Vector3d(0, 0, 0.65)).norm(), 0, 1e-12);
  // Left tool at home (0.5, 0.3): shoulder (0, 0.2, 0.1) on the torso, then 0.3 m
  // at 0.5 rad and 0.25 m at 0.8 rad about z.
  const Eigen::Vector3d p_tool(0.3 * std::cos(0.5) + 0.25 * std::cos(0.8),
                               0.2 + 0.3 * std::sin(0.5) + 0.25 * std::sin(0.8), 0.1);
  const Configuration X_tool = m->linkPose(q, m->linkIndex("l_tool"));
  EXPECT_NEAR((X_tool.p - (p_tool + Eigen::Vector3d(0, 0, 0.65))).norm(), 0, 1e-12);
  // The chain's base is the torso: its FK gives the tool in the torso frame.
  const Arm& left = m->arm(0);
  EXPECT_EQ(left.chain.dof(), 2);
  EXPECT_NEAR((left.chain.pose(left.home).p - p_tool).norm(), 0, 1e-12);
  // Whatever the joint vector says, the lift stays: FK of the whole tree agrees with
  // the chain composed on the torso's pose.
  Workspace ws(*m);
  ws.q.setConstant(0.3);
  updateKinematics(*m, Configuration::identity(), ws);
  EXPECT_NEAR(ws.X_WL[m->linkIndex("torso_link")].p.z(), 0.65, 1e-12);
  ArmVector q_arm = ArmVector::Zero();
  q_arm.head(2).setConstant(0.3);
  const Eigen::Vector3d p_W = ws.X_WL[m->linkIndex("l_tool")].p;
  EXPECT_NEAR((p_W - (X_torso.p + left.chain.pose(q_arm).p)).norm(), 0, 1e-12);
}

TEST(HeldJoints, AnUnheldJointBelowAnArmsBaseIsAnErrorNamingIt) {
  try {
    (void)RobotModel::load(torsoDir() / "torso_arms.urdf", torsoDir() / "groups_unheld.yaml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "arms[0].base_link");
    EXPECT_NE(e.message().find("torso_lift_joint"), std::string::npos) << e.what();
  }
}

TEST(HeldJoints, BadHeldJointsAreRefusedWithTheirField) {
  const fs::path dir = fs::temp_directory_path() / ("regrip_held_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto load = [&](const std::string& held) {
    std::ofstream(dir / "g.yaml") << "format: regrip-groups/1\nheld_joints: {" << held
                                  << "}\narms:\n  - {name: left, base_link: torso_link, tip_link: l_tool}\n";
    try {
      (void)RobotModel::load(torsoDir() / "torso_arms.urdf", dir / "g.yaml");
    } catch (const InputError& e) {
      return std::string(e.field()) + ": " + e.message();
    }
    return std::string("loaded");
  };
  EXPECT_NE(load("torso_lift_joint: 0.5").find("held_joints.torso_lift_joint: value"), std::string::npos)
      << load("torso_lift_joint: 0.5");  // beyond the 0.3 m limit
  EXPECT_NE(load("torso_lift_joint: 0.1, no_joint: 0").find("no joint 'no_joint'"), std::string::npos);
  EXPECT_NE(load("torso_lift_joint: 0.1, l_tool_joint: 0").find("fixed already"), std::string::npos);
  EXPECT_EQ(load("torso_lift_joint: 0.0"), "loaded");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace regrip::robot
