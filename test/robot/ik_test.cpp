// IK round trips, tracking continuity, the jump and no-solution reports.
#include "regrip/robot/ik.hpp"

#include <gtest/gtest.h>

#include "regrip/robot/model.hpp"
#include "test_util.hpp"

namespace regrip::robot {
namespace {

double positionError(const KinematicChain& c, const ArmVector& q, const Configuration& X) {
  return (c.pose(q).p - X.p).norm();
}
double orientationError(const KinematicChain& c, const ArmVector& q, const Configuration& X) {
  return rotationAngle(c.pose(q).q.inverse() * X.q);
}

TEST(Ik, ColdRoundTripsOnThePr2Arms) {
  const auto model = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
  Rng rng(11);
  const IkParams P;
  for (int arm = 0; arm < 2; ++arm) {
    const auto& chain = model->arm(arm).chain;
    int solved = 0;
    for (int i = 0; i < 500; ++i) {
      const Configuration X = chain.pose(chain.random(rng));
      const IkResult r = solveIk(chain, X, chain.middle(), rng, P);
      if (!r.solved()) continue;
      ++solved;
      EXPECT_TRUE(chain.withinLimits(r.q));
      EXPECT_LE(positionError(chain, r.q, X), P.position_tolerance * 1.0001);
      EXPECT_LE(orientationError(chain, r.q, X), P.orientation_tolerance * 1.0001);
    }
    EXPECT_GE(solved, 498) << "arm " << arm;  // the benchmark measures the rate; this guards regressions
  }
}

TEST(Ik, UnreachableTargetReportsNoSolutionWithinBudget) {
  const auto model = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
  const auto& chain = model->arm(0).chain;
  Rng rng(1);
  IkParams P;
  P.max_attempts = 20;
  P.wall_guard_s = 60.0;  // the attempt limit, not the machine's speed, must end the solve
  const Configuration far(Eigen::Vector3d(3, 0, 0), Eigen::Quaterniond::Identity());
  const IkResult r = solveIk(chain, far, chain.middle(), rng, P);
  EXPECT_EQ(r.status, IkStatus::kNoSolution);
  EXPECT_EQ(r.attempts, 20);
  EXPECT_GT(r.position_error, 1.0);
  EXPECT_FALSE(r.guard_fired);
}

TEST(Ik, IdenticalFailingColdSolvesUseTheSameAttemptsAtTheDefaults) {
  // Deterministic budget: at the default parameters a failing cold solve ends on
  // max_attempts, not on the clock, so two identical solves spend the same number
  // of restarts and give the same answer (the former CPU-time budget gave 109 to 113).
  const auto model = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
  const auto& chain = model->arm(0).chain;
  const IkParams P;
  const Configuration far(Eigen::Vector3d(3, 0, 0), Eigen::Quaterniond::Identity());
  Rng rng_a(7), rng_b(7);
  const IkResult a = solveIk(chain, far, chain.middle(), rng_a, P);
  const IkResult b = solveIk(chain, far, chain.middle(), rng_b, P);
  EXPECT_EQ(a.status, IkStatus::kNoSolution);
  EXPECT_EQ(a.attempts, P.max_attempts);
  EXPECT_EQ(b.attempts, a.attempts);
  EXPECT_EQ(b.iterations, a.iterations);
  EXPECT_EQ(b.q, a.q);
  EXPECT_FALSE(a.guard_fired);
  EXPECT_FALSE(b.guard_fired);
}

TEST(Ik, TheWallTimeGuardEndsRunawayWorkAndSaysSo) {
  const auto model = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
  const auto& chain = model->arm(0).chain;
  Rng rng(1);
  IkParams P;
  P.max_attempts = 1 << 30;  // runaway: would take hours
  P.wall_guard_s = 1e-9;     // fires after the first attempt
  const Configuration far(Eigen::Vector3d(3, 0, 0), Eigen::Quaterniond::Identity());
  const IkResult r = solveIk(chain, far, chain.middle(), rng, P);
  EXPECT_EQ(r.status, IkStatus::kNoSolution);
  EXPECT_TRUE(r.guard_fired);
  EXPECT_LT(r.attempts, P.max_attempts);
}

TEST(Ik, TrackingFollowsASmoothPathWithoutJumps) {
  const auto model = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
  const auto& chain = model->arm(1).chain;
  Rng rng(12);
  const ArmVector a = chain.random(rng), b = chain.random(rng);
  ArmVector prev = a;
  const int n = 400;
  for (int k = 1; k <= n; ++k) {
    const ArmVector q = a + (b - a) * double(k) / n;
    const IkResult r = trackIk(chain, chain.pose(q), prev);
    ASSERT_TRUE(r.solved()) << "step " << k << ": " << toString(r.status);
    EXPECT_LE((r.q - prev).cwiseAbs().maxCoeff(), IkParams{}.max_joint_step);
    prev = r.q;
  }
}

TEST(Ik, TrackingReportsAJumpBeyondTheBound) {
  const auto model = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
  const auto& chain = model->arm(0).chain;
  Rng rng(13);
  const ArmVector q = chain.random(rng);
  ArmVector previous = q;
  previous[3] = std::min(q[3] + 0.2, chain.upper()[3]);  // elbow 0.2 rad off
  IkParams P;
  P.max_joint_step = 0.05;
  const IkResult r = trackIk(chain, chain.pose(q), previous, P);
  EXPECT_EQ(r.status, IkStatus::kJump);
}

// The 6-DOF test arm's first joint is limited to +-1 rad, and no other IK branch
// reaches a pose that needs it beyond: a path of tool poses that drives j1 through
// its limit must be reported stopped exactly there.
TEST(Ik, TrackingThroughAJointLimitStopsAtTheLimit) {
  LoadOptions opts;
  opts.package_path = {test::testData() / "robot" / "ros_pkg"};
  const auto model = RobotModel::load(test::testArmUrdf(), test::testArmGroups(), opts);
  const auto& chain = model->arm(0).chain;
  ASSERT_EQ(chain.dof(), 6);
  ArmVector q0 = ArmVector::Zero();
  q0 << 0.5, 0.3, -0.8, 0.2, 0.6, 0.1, 0;
  ArmVector prev = q0;
  int stopped = -1;
  IkStatus why = IkStatus::kSolved;
  for (int k = 1; k <= 100; ++k) {
    ArmVector q = q0;
    q[0] = 0.5 + 0.01 * k;  // reaches the limit 1.0 at k = 50
    const IkResult r = trackIk(chain, chain.pose(q), prev);
    if (!r.solved()) {
      stopped = k;
      why = r.status;
      break;
    }
    prev = r.q;
  }
  EXPECT_EQ(stopped, 51);
  EXPECT_NE(why, IkStatus::kSolved);
  EXPECT_NEAR(prev[0], 1.0, 1e-6);
}

}  // namespace
}  // namespace regrip::robot
