// Robot collision with several arms (docs/robot.md, "Robot collision"): the other
// arm, and the held object against every link but the holding arms' fingers.
#include "regrip/robot/collision.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

#include "regrip/collision/world.hpp"
#include "regrip/robot/model.hpp"
#include "regrip/robot/workspace.hpp"
#include "test_util.hpp"

namespace regrip::robot {
namespace {

using Eigen::Vector3d;

// An arm index must not convert to a set of holding arms (the old int argument).
static_assert(!std::is_convertible_v<int, HoldingArms>);

class RobotCollision : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = RobotModel::load(test::pr2Urdf(), test::pr2Groups()); }
  static void TearDownTestSuite() { model_.reset(); }
  void SetUp() override {
    // No fixed bodies; the held object is a 1 cm cube.
    world_ = std::make_unique<collision::CollisionWorld>(Metric(0.05), 0.0005);
    world_->setMovable("block", geometry::Shape::box(Vector3d::Constant(0.01)));
    checker_ = std::make_unique<RobotCollisionChecker>(model_, *world_);
    ws_ = std::make_unique<Workspace>(*model_);
    ws_->q = model_->defaultVariables();  // arms at home, grippers closed
    update();
  }
  void update() { updateKinematics(*model_, Configuration(), *ws_); }
  int link(const std::string& name) const {
    const int l = model_->linkIndex(name);
    EXPECT_GE(l, 0) << name;
    return l;
  }
  // The point p (in link `name`'s frame) in the world.
  Vector3d at(const std::string& name, const Vector3d& p) const {
    const Frame& X = ws_->X_WL[std::size_t(link(name))];
    return X.p + X.R * p;
  }
  static inline std::shared_ptr<const RobotModel> model_;
  std::unique_ptr<collision::CollisionWorld> world_;
  std::unique_ptr<RobotCollisionChecker> checker_;
  std::unique_ptr<Workspace> ws_;
};

TEST(HoldingArmsSet, OfWithHasEmpty) {
  EXPECT_TRUE(HoldingArms::none().empty());
  const HoldingArms a = HoldingArms::of(1);
  EXPECT_TRUE(a.has(1));
  EXPECT_FALSE(a.has(0));
  const HoldingArms b = a.with(0);
  EXPECT_TRUE(b.has(0) && b.has(1));
  EXPECT_EQ(b.mask, 3u);
  EXPECT_FALSE(b.has(-1));
  EXPECT_THROW((void)HoldingArms::of(32), std::logic_error);
}

TEST_F(RobotCollision, ArmsPosedIntoEachOtherCollide) {
  // Both shoulders panned inwards by 0.7 rad, the arms otherwise straight and
  // level: the joint vectors are mirror images (pan, upper-arm roll, forearm roll
  // and wrist roll change sign), and the robot is symmetric about the torso's xz
  // plane, so each upper arm crosses that plane where the other one does.
  const int left = model_->armIndex("left"), right = model_->armIndex("right");
  ArmVector qL = ArmVector::Zero();
  qL[0] = -0.7;
  setArm(*model_, left, qL, *ws_);
  update();
  // The left arm alone, inwards, touches nothing (the right one is at home).
  EXPECT_TRUE(checker_->check(*ws_).free) << checker_->check(*ws_).str();
  setArm(*model_, right, -qL, *ws_);
  update();
  // FK, checked against the hand reasoning: the shoulder lift sits 0.1 m out along
  // the panned direction (cos -0.7, sin -0.7) from the pan axis at y = 0.188, so
  // the upper arm's axis point 0.28 m further (inside its sphere of radius 0.06 m
  // at 0.25 m) is at y = 0.188 - 0.38 sin 0.7 = -0.057, past the plane y = 0; the
  // right arm's point is its mirror image.
  const Vector3d pl = at("l_upper_arm_link", Vector3d(0.28, 0, 0)), pr = at("r_upper_arm_link", Vector3d(0.28, 0, 0));
  EXPECT_NEAR(at("torso_lift_link", Vector3d::Zero()).y(), 0.0, 1e-12);
  EXPECT_NEAR(pl.y(), 0.188 - 0.38 * std::sin(0.7), 1e-9);
  EXPECT_NEAR(pl.x(), pr.x(), 1e-9);
  EXPECT_NEAR(pl.y(), -pr.y(), 1e-9);
  EXPECT_NEAR(pl.z(), pr.z(), 1e-9);
  const CollisionReport c = checker_->check(*ws_);
  ASSERT_FALSE(c.free);
  // One link of each arm.
  const bool lr = c.a.rfind("l_", 0) == 0 && c.b.rfind("r_", 0) == 0;
  const bool rl = c.a.rfind("r_", 0) == 0 && c.b.rfind("l_", 0) == 0;
  EXPECT_TRUE(lr || rl) << c.str();
  // Checking only the pairs the left arm changes still finds it.
  EXPECT_FALSE(checker_->check(*ws_, nullptr, {}, left).free);
}

TEST_F(RobotCollision, AHeldObjectInTheUpperArmCollidesThoughTheArmHoldsIt) {
  // The cube at the centre of the left upper arm's outer collision sphere (radius
  // 0.06 m): inside the arm that holds it, which only its fingers may touch.
  const Configuration X_WO(at("l_upper_arm_link", Vector3d(0.25, 0, 0)), Eigen::Quaterniond::Identity());
  const int left = model_->armIndex("left"), right = model_->armIndex("right");
  for (const HoldingArms h : {HoldingArms::none(), HoldingArms::of(left), HoldingArms::of(left).with(right)}) {
    const CollisionReport c = checker_->check(*ws_, &X_WO, h);
    ASSERT_FALSE(c.free) << "holding mask " << h.mask;
    EXPECT_EQ(c.a, "l_upper_arm_link");
    EXPECT_EQ(c.b, "block");
  }
  // Without the object nothing collides (the robot at home is free).
  EXPECT_TRUE(checker_->check(*ws_).free);
}

TEST_F(RobotCollision, OnlyTheHoldingArmsFingersMayTouchTheObject) {
  // The cube at the centre of the left gripper's left finger box (closed gripper):
  // it overlaps the finger (and touches the other finger's face), and is clear of
  // the palm (which ends 27 mm behind the finger's centre).
  const Configuration X_WO(at("l_gripper_l_finger_link", Vector3d(-0.0175, 0.005, 0)), Eigen::Quaterniond::Identity());
  const int left = model_->armIndex("left"), right = model_->armIndex("right");
  EXPECT_TRUE(checker_->check(*ws_, &X_WO, HoldingArms::of(left)).free)
      << checker_->check(*ws_, &X_WO, HoldingArms::of(left)).str();
  EXPECT_TRUE(checker_->check(*ws_, &X_WO, HoldingArms::of(right).with(left)).free);
  // Nobody holding, or only the right arm: the left fingers are ordinary links.
  for (const HoldingArms h : {HoldingArms::none(), HoldingArms::of(right)}) {
    const CollisionReport c = checker_->check(*ws_, &X_WO, h);
    ASSERT_FALSE(c.free) << "holding mask " << h.mask;
    EXPECT_TRUE(c.a == "l_gripper_l_finger_link" || c.a == "l_gripper_r_finger_link") << c.str();
    EXPECT_EQ(c.b, "block");
  }
}

TEST_F(RobotCollision, GripperLinksAreThePalmAndFingers) {
  const int left = model_->armIndex("left");
  std::vector<std::string> names;
  for (int l : gripperLinks(*model_, left)) names.push_back(model_->links()[l].name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"l_gripper_palm_link", "l_gripper_l_finger_link", "l_gripper_r_finger_link"}));
}

}  // namespace
}  // namespace regrip::robot
