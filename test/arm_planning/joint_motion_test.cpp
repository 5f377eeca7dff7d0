// Straight joint-space motions: the step count, the states a segment check visits,
// the first invalid fraction, and densification. Expected values are hand-computed
// from step sizes that are exact in binary (1/8, 1/4), so no rounding blurs them.
#include "regrip/arm_planning/joint_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "joint_box_validity.hpp"

namespace regrip::arm_planning {
namespace {

using test::ForbiddenBoxes;
using test::JointBox;
using test::pr2;

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd q(int(v.size()));
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

TEST(JointSteps, LargestCoordinateOverTheBoundRoundedUp) {
  EXPECT_EQ(jointSteps(vec({0, 0}), vec({1.0, -0.5}), 0.125), 8);   // 1 / 0.125
  EXPECT_EQ(jointSteps(vec({0, 0}), vec({0.3, -1.05}), 0.125), 9);  // 1.05 / 0.125 = 8.4
  EXPECT_EQ(jointSteps(vec({2, 2}), vec({2, 2}), 0.125), 1);        // no motion: one step
  EXPECT_THROW((void)jointSteps(vec({0}), vec({0, 1}), 0.1), std::logic_error);
  EXPECT_THROW((void)jointSteps(vec({0}), vec({1}), 0.0), std::logic_error);
}

class JointMotionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    q_a = pr2().defaultVariables();
    pan = arm().variables[0];
    elbow = arm().variables[3];
    q_a[pan] = 0.0;
    q_a[elbow] = -1.0;
    q_b = q_a;
    q_b[pan] = 1.0;  // one joint moves 1 rad; the elbow moves 0.25 rad
    q_b[elbow] = -0.75;
    boxes.a = pan;
    boxes.b = elbow;
  }
  const robot::Arm& arm() const { return pr2().arm(0); }

  Eigen::VectorXd q_a, q_b;
  int pan = -1, elbow = -1;
  ForbiddenBoxes boxes;
};

TEST_F(JointMotionTest, VisitsEveryEighthAndNotTheStart) {
  std::vector<Eigen::VectorXd> seen;
  const JointMotionCheck c = checkJointMotion(
      pr2(), 0, q_a, q_b,
      [&](const Eigen::VectorXd& q) {
        seen.push_back(q);
        return true;
      },
      0.125);
  EXPECT_TRUE(c.valid());
  EXPECT_EQ(c.steps, 8);
  EXPECT_EQ(c.checks, 8);
  EXPECT_DOUBLE_EQ(c.last_valid, 1.0);
  ASSERT_EQ(seen.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(seen[i][pan], 0.125 * (i + 1)) << i;
    EXPECT_DOUBLE_EQ(seen[i][elbow], -1.0 + 0.03125 * (i + 1)) << i;
  }
  EXPECT_TRUE(seen.back() == q_b);  // the end state exactly
}

TEST_F(JointMotionTest, FirstInvalidFraction) {
  boxes.boxes = {{0.6, 0.7, -2, 0}};  // pan in [0.6, 0.7]: the state at 5/8 is the first inside
  const JointMotionCheck c = checkJointMotion(pr2(), 0, q_a, q_b, boxes.callback(), 0.125);
  ASSERT_FALSE(c.valid());
  EXPECT_DOUBLE_EQ(*c.first_invalid, 0.625);
  EXPECT_DOUBLE_EQ(c.last_valid, 0.5);
  EXPECT_EQ(c.checks, 5);  // stops at the first invalid state
  EXPECT_EQ(boxes.calls, 5);
}

TEST_F(JointMotionTest, ResolutionIsExactlyThePerJointStep) {
  // A slab 0.01 rad thick around pan = 3/8: a multiple of 1/8, but not of 1/4.
  boxes.boxes = {{0.37, 0.38, -2, 0}};
  EXPECT_FALSE(checkJointMotion(pr2(), 0, q_a, q_b, boxes.callback(), 0.125).valid());
  EXPECT_TRUE(checkJointMotion(pr2(), 0, q_a, q_b, boxes.callback(), 0.25).valid());
}

TEST_F(JointMotionTest, RefusesMotionOutsideTheArm) {
  Eigen::VectorXd other = q_b;
  other[pr2().arm(1).variables[0]] += 0.1;  // the other arm moves
  EXPECT_THROW((void)checkJointMotion(pr2(), 0, q_a, other, boxes.callback(), 0.1), std::logic_error);
  EXPECT_THROW((void)checkJointMotion(pr2(), 2, q_a, q_b, boxes.callback(), 0.1), std::logic_error);
}

TEST(DensifyJointPath, KeepsWaypointsAndBoundsEveryStep) {
  const std::vector<Eigen::VectorXd> w{vec({0, 0}), vec({1, 0.25}), vec({1, 0.25}), vec({0.5, 0.25})};
  const auto d = densifyJointPath(w, 0.125);
  // 8 steps for the first segment (1 / 0.125), 1 for the repeated point, 4 for 0.5 / 0.125.
  ASSERT_EQ(d.size(), 1u + 8 + 1 + 4);
  EXPECT_TRUE(d[0] == w[0]);
  EXPECT_TRUE(d[8] == w[1]);
  EXPECT_TRUE(d[9] == w[2]);
  EXPECT_TRUE(d[13] == w[3]);
  for (std::size_t k = 0; k + 1 < d.size(); ++k) EXPECT_LE((d[k + 1] - d[k]).cwiseAbs().maxCoeff(), 0.125 + 1e-12);
  EXPECT_DOUBLE_EQ(d[4][0], 0.5);  // halfway along the first segment
  EXPECT_DOUBLE_EQ(d[4][1], 0.125);
  EXPECT_EQ(densifyJointPath({vec({1, 2})}, 0.1).size(), 1u);
}

}  // namespace
}  // namespace regrip::arm_planning
