// FK against an independent computation, the Jacobian against finite differences.
#include "regrip/robot/kinematics.hpp"

#include <gtest/gtest.h>

#include "regrip/robot/model.hpp"
#include "regrip/robot/workspace.hpp"
#include "test_util.hpp"

namespace regrip::robot {
namespace {

using Eigen::AngleAxisd;
using Eigen::Isometry3d;
using Eigen::Translation3d;
using Eigen::Vector3d;

// The PR2 arm written out by hand from docs/robot.md's joint list (shoulder at
// y = +-0.188 on the torso, lift at +0.1, elbow at +0.4, wrist at +0.321, tool
// 0.18 beyond the wrist roll), with no code shared with KinematicChain.
Isometry3d pr2ByHand(const ArmVector& q, double side) {
  Isometry3d T = Isometry3d::Identity();
  T = T * Translation3d(0, 0.188 * side, 0) * AngleAxisd(q[0], Vector3d::UnitZ());
  T = T * Translation3d(0.1, 0, 0) * AngleAxisd(q[1], Vector3d::UnitY());
  T = T * AngleAxisd(q[2], Vector3d::UnitX());
  T = T * Translation3d(0.4, 0, 0) * AngleAxisd(q[3], Vector3d::UnitY());
  T = T * AngleAxisd(q[4], Vector3d::UnitX());
  T = T * Translation3d(0.321, 0, 0) * AngleAxisd(q[5], Vector3d::UnitY());
  T = T * AngleAxisd(q[6], Vector3d::UnitX());
  return T * Translation3d(0.18, 0, 0);
}

class Pr2Kinematics : public ::testing::Test {
 protected:
  void SetUp() override { model_ = RobotModel::load(test::pr2Urdf(), test::pr2Groups()); }
  std::shared_ptr<const RobotModel> model_;
};

TEST_F(Pr2Kinematics, ForwardKinematicsMatchesTheJointListComposedByHand) {
  Rng rng(7);
  for (int arm = 0; arm < 2; ++arm) {
    const auto& chain = model_->arm(arm).chain;
    ASSERT_EQ(chain.dof(), 7);
    for (int i = 0; i < 200; ++i) {
      const ArmVector q = chain.random(rng);
      const Frame X = chain.forward(q);
      const Isometry3d T = pr2ByHand(q, arm == 0 ? 1.0 : -1.0);
      EXPECT_LT((X.p - T.translation()).norm(), 1e-12);
      EXPECT_LT((X.R - T.linear()).norm(), 1e-12);
    }
  }
}

TEST_F(Pr2Kinematics, ChainAgreesWithTheWholeTreeForwardKinematics) {
  Rng rng(8);
  Workspace ws(*model_);
  const Configuration X_WR(Vector3d(0.3, -0.2, 0.1), Eigen::Quaterniond(AngleAxisd(0.4, Vector3d::UnitZ())));
  for (int i = 0; i < 50; ++i) {
    for (int arm = 0; arm < 2; ++arm) setArm(*model_, arm, model_->arm(arm).chain.random(rng), ws);
    updateKinematics(*model_, X_WR, ws);
    for (int arm = 0; arm < 2; ++arm) {
      const Arm& a = model_->arm(arm);
      const Frame X_WT = ws.X_WL[a.base_link] * a.chain.forward(getArm(*model_, arm, ws));
      EXPECT_LT((X_WT.p - ws.X_WL[a.tip_link].p).norm(), 1e-12);
      EXPECT_LT((X_WT.R - ws.X_WL[a.tip_link].R).norm(), 1e-12);
    }
  }
}

TEST_F(Pr2Kinematics, JacobianMatchesFiniteDifferences) {
  Rng rng(9);
  const auto& chain = model_->arm(0).chain;
  const double h = 1e-6;
  for (int i = 0; i < 100; ++i) {
    const ArmVector q = chain.random(rng);
    ArmJacobian J;
    chain.forward(q, J);
    for (int j = 0; j < 7; ++j) {
      ArmVector qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const Frame Xp = chain.forward(qp), Xm = chain.forward(qm);
      const Vector3d v = (Xp.p - Xm.p) / (2 * h);
      const Vector3d w = rotationError(Xp.R, Xm.R) / (2 * h);
      EXPECT_LT((J.block<3, 1>(0, j) - v).norm(), 1e-7) << "joint " << j;
      EXPECT_LT((J.block<3, 1>(3, j) - w).norm(), 1e-7) << "joint " << j;
    }
  }
}

TEST(Kinematics, PrismaticJointsAndPaddingColumns) {
  // A 2-joint chain (revolute z, prismatic x): FK by hand, Jacobian columns 2..6 zero.
  ChainJoint r{"r", ChainJointType::kRevolute, Frame(), Vector3d::UnitZ(), -3, 3, false};
  ChainJoint p{"p",
               ChainJointType::kPrismatic,
               Frame(Eigen::Matrix3d::Identity(), Vector3d(0.5, 0, 0)),
               Vector3d::UnitX(),
               0,
               1,
               false};
  const KinematicChain chain({r, p}, Frame(Eigen::Matrix3d::Identity(), Vector3d(0.1, 0, 0)));
  ArmVector q = ArmVector::Zero();
  q[0] = M_PI / 2;
  q[1] = 0.25;
  ArmJacobian J;
  const Frame X = chain.forward(q, J);
  EXPECT_LT((X.p - Vector3d(0, 0.85, 0)).norm(), 1e-12);
  EXPECT_LT((J.col(0) - (Eigen::Matrix<double, 6, 1>() << -0.85, 0, 0, 0, 0, 1).finished()).norm(), 1e-12);
  EXPECT_LT((J.col(1) - (Eigen::Matrix<double, 6, 1>() << 0, 1, 0, 0, 0, 0).finished()).norm(), 1e-12);
  EXPECT_EQ(J.rightCols(5).norm(), 0.0);
}

TEST(Kinematics, RotationErrorIsTheRotationVector) {
  const Eigen::Matrix3d A = AngleAxisd(0.3, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d B = AngleAxisd(-0.5, Vector3d::UnitY()).toRotationMatrix();
  const Vector3d e = rotationError(A, B);
  const AngleAxisd aa(A * B.transpose());
  EXPECT_LT((e - aa.angle() * aa.axis()).norm(), 1e-12);
  EXPECT_LT(rotationError(A, A).norm(), 1e-15);
}

}  // namespace
}  // namespace regrip::robot
