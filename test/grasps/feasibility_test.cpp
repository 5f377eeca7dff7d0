// Grasp feasibility at a pose and along an object path (paper section III-B).
#include <gtest/gtest.h>

#include "fixture.hpp"

namespace regrip::grasps {
namespace {

using Eigen::Vector3d;

// A tool pose approaching the card along -y (from the robot's side), the fingers
// closing vertically.
Configuration toolFacingCard(const Vector3d& p) {
  Eigen::Matrix3d R;
  R.col(0) = Vector3d(0, -1, 0);
  R.col(1) = Vector3d(0, 0, 1);
  R.col(2) = R.col(0).cross(R.col(1));
  return {p, Eigen::Quaterniond(R)};
}

class Feasibility : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto& b = test::Bundled::get();
    set_ = test::subset(b.robot.grasps, {"aligned_194"});
    checker_ = std::make_unique<GraspChecker>(b.robot.model, b.robot.X_WR, b.puzzle.scene.world(), set_);
    ws_ = std::make_unique<GraspWorkspace>(*checker_);
  }
  // The object pose that puts grasp 0's tool frame at X_WT.
  Configuration objectFor(const Configuration& X_WT) const { return X_WT * set_.grasps[0].grasp_pose.inverse(); }
  std::vector<Configuration> translate(const Configuration& X, const Vector3d& d) const {
    return {X, Configuration(X.p + d, X.q)};
  }
  GraspSet set_;
  std::unique_ptr<GraspChecker> checker_;
  std::unique_ptr<GraspWorkspace> ws_;
};

TEST_F(Feasibility, AGraspInFrontOfTheCardIsFeasible) {
  Rng rng(1);
  const auto f = checkAtPose(*checker_, *ws_, 0, 0, objectFor(toolFacingCard({0, 0.15, 0})), rng);
  ASSERT_TRUE(f.feasible) << toString(f.reason) << " " << f.hit.str();
  // The solution really puts the tool there.
  const Configuration X_BT = checker_->toolTarget(0, 0, objectFor(toolFacingCard({0, 0.15, 0})));
  EXPECT_LT((checker_->model().arm(0).chain.pose(f.q).p - X_BT.p).norm(), 1e-4);
}

TEST_F(Feasibility, AGraspWhoseArmWouldPassThroughTheCardIsInfeasible) {
  // The same approach, behind the card: palm and fingers would pass through it.
  for (int arm = 0; arm < 2; ++arm) {
    Rng rng(2);
    const auto f = checkAtPose(*checker_, *ws_, arm, 0, objectFor(toolFacingCard({0, -0.05, 0})), rng);
    EXPECT_FALSE(f.feasible);
    EXPECT_EQ(f.reason, Stop::kCollision);
    EXPECT_EQ(f.hit.b, "card") << f.hit.str();
  }
}

TEST_F(Feasibility, FollowingAPathIntoTheCardStopsAtTheFingertipContact) {
  Rng rng(3);
  const Configuration X0 = objectFor(toolFacingCard({0, 0.15, 0}));
  const auto path = translate(X0, {0, -0.2, 0});
  const auto r = followPath(*checker_, *ws_, 0, 0, path, 0.0, rng);
  EXPECT_EQ(r.stop, Stop::kCollision);
  EXPECT_EQ(r.hit.b, "card") << r.hit.str();
  // Fingertips 15 mm beyond the tool frame, card faces at y = +-1.5 mm.
  EXPECT_NEAR(r.distance, 0.15 - 0.015 - 0.0015, 0.0015);
  EXPECT_GT(r.states, 200);  // stepped at the scene's 0.5 mm resolution

  // From a start point further along, and with a distance limit.
  const auto later = followPath(*checker_, *ws_, 0, 0, path, 0.05, rng);
  EXPECT_NEAR(later.distance, r.distance - 0.05, 0.0015);
  const auto limited = followPath(*checker_, *ws_, 0, 0, path, 0.0, rng, 0.03);
  EXPECT_EQ(limited.stop, Stop::kLimit);
  EXPECT_DOUBLE_EQ(limited.distance, 0.03);
}

TEST_F(Feasibility, AFreePathIsFollowedToItsEnd) {
  Rng rng(4);
  const Configuration X0 = objectFor(toolFacingCard({0, 0.15, 0}));
  const auto path = translate(X0, {0.0, 0.0, 0.03});
  const auto r = followPath(*checker_, *ws_, 0, 0, path, 0.0, rng);
  EXPECT_EQ(r.stop, Stop::kEndOfPath);
  EXPECT_NEAR(r.distance, 0.03, 1e-12);
}

TEST_F(Feasibility, APathOutOfReachStopsForLackOfIk) {
  Rng rng(5);
  const Configuration X0 = objectFor(toolFacingCard({0, 0.15, 0}));
  const auto r = followPath(*checker_, *ws_, 0, 0, translate(X0, {-0.1, 0.0, -1.5}), 0.0, rng);
  EXPECT_TRUE(r.stop == Stop::kNoIk || r.stop == Stop::kCollision) << toString(r.stop);
  EXPECT_GT(r.distance, 0.0);
  EXPECT_LT(r.distance, pathLength(checker_->metric(), translate(X0, {-0.1, 0.0, -1.5})));
}

}  // namespace
}  // namespace regrip::grasps
