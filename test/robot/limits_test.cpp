// Joint bounds: the URDF <limit>, narrowed by <safety_controller> soft limits by
// default (LoadOptions::soft_limits; docs/robot.md, "Joint limits"), and the bundled
// arm's corrected wrist flex limit.
#include <gtest/gtest.h>

#include "regrip/robot/model.hpp"
#include "test_util.hpp"

namespace regrip::robot {
namespace {

namespace fs = std::filesystem;

fs::path torsoUrdf() { return test::testData() / "robot" / "torso" / "torso_arms.urdf"; }
fs::path torsoGroups() { return test::testData() / "robot" / "torso" / "groups.yaml"; }

const Joint& joint(const RobotModel& m, const char* name) { return m.joints()[m.jointIndex(name)]; }

TEST(Limits, SoftLimitsNarrowTheBoundsByDefault) {
  const auto m = RobotModel::load(torsoUrdf(), torsoGroups());
  // r_elbow: <limit> [-2.5, 2.5], soft [-1, 1].
  EXPECT_DOUBLE_EQ(joint(*m, "r_elbow_joint").lower, -1.0);
  EXPECT_DOUBLE_EQ(joint(*m, "r_elbow_joint").upper, 1.0);
  // l_elbow: a safety_controller with k_velocity only has no soft limit (urdfdom
  // would read the absent attributes as 0).
  EXPECT_DOUBLE_EQ(joint(*m, "l_elbow_joint").lower, -2.5);
  EXPECT_DOUBLE_EQ(joint(*m, "l_elbow_joint").upper, 2.5);
  // l_shoulder: soft [-1.9, 3] within <limit> [-2, 2]: the lower narrows, the upper
  // never widens beyond the limit.
  EXPECT_DOUBLE_EQ(joint(*m, "l_shoulder_joint").lower, -1.9);
  EXPECT_DOUBLE_EQ(joint(*m, "l_shoulder_joint").upper, 2.0);
  // The arm chains (IK, sampling) use the same bounds.
  EXPECT_DOUBLE_EQ(m->arm(1).chain.lower()[1], -1.0);
  EXPECT_DOUBLE_EQ(m->arm(1).chain.upper()[1], 1.0);
}

TEST(Limits, HardLimitsWhenAsked) {
  LoadOptions opts;
  opts.soft_limits = false;
  const auto m = RobotModel::load(torsoUrdf(), torsoGroups(), opts);
  EXPECT_DOUBLE_EQ(joint(*m, "r_elbow_joint").lower, -2.5);
  EXPECT_DOUBLE_EQ(joint(*m, "r_elbow_joint").upper, 2.5);
  EXPECT_DOUBLE_EQ(joint(*m, "l_shoulder_joint").lower, -2.0);
  EXPECT_DOUBLE_EQ(m->arm(1).chain.lower()[1], -2.5);
}

TEST(Limits, TheBundledWristFlexIsThePr2sCorrectedRange) {
  // pr2_description since 2010: wrist flex [-2.18, 0] rad (was [-2.094, 0], i.e. -120 degrees).
  const auto m = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
  for (const char* j : {"l_wrist_flex_joint", "r_wrist_flex_joint"}) {
    EXPECT_DOUBLE_EQ(joint(*m, j).lower, -2.18) << j;
    EXPECT_DOUBLE_EQ(joint(*m, j).upper, 0.0) << j;
  }
  EXPECT_DOUBLE_EQ(m->arm(0).chain.lower()[5], -2.18);
}

}  // namespace
}  // namespace regrip::robot
