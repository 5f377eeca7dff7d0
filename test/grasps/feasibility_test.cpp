// Grasp feasibility at a pose and along an object path (paper section III-B).
#include <gtest/gtest.h>

#include <cmath>

#include "fixture.hpp"
#include "regrip/grasps/zones.hpp"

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
  // Straight up, where nothing stands: the arm runs out of reach, it hits nothing.
  Rng rng(5);
  const Configuration X0 = objectFor(toolFacingCard({0, 0.15, 0}));
  const auto path = translate(X0, {0.0, 0.0, 1.5});
  const auto r = followPath(*checker_, *ws_, 0, 0, path, 0.0, rng);
  EXPECT_EQ(r.stop, Stop::kNoIk) << toString(r.stop) << " " << r.hit.str();
  EXPECT_GT(r.distance, 0.0);
  // The reach bound: the tool is at most 0.1 (pan to lift) + 0.4 (upper arm) +
  // 0.321 (forearm) + 0.18 (wrist to tool) m from the shoulder pan joint.
  const auto& model = checker_->model();
  const Configuration X_WS =
      checker_->robotPose() * model.linkPose(checker_->homeVariables(), model.linkIndex("l_shoulder_pan_link"));
  const Eigen::Vector3d t0 = toolFacingCard({0, 0.15, 0}).p - X_WS.p;
  // |t0 + s z| = R  =>  s = -t0.z + sqrt(t0.z^2 - |t0|^2 + R^2)
  const double R = 0.1 + 0.4 + 0.321 + 0.18;
  const double s_max = -t0.z() + std::sqrt(t0.z() * t0.z() - t0.squaredNorm() + R * R);
  EXPECT_LE(r.distance, s_max);
  EXPECT_LT(s_max, 1.5);
}

// ---- several arms: the other arm's joints and a hand-off --------------------------

class HandOff : public Feasibility {
 protected:
  void SetUp() override {
    const auto& b = test::Bundled::get();
    set_ = b.robot.grasps;  // every grasp: the left arm holds at aligned_194, the right looks for another
    checker_ = std::make_unique<GraspChecker>(b.robot.model, b.robot.X_WR, b.puzzle.scene.world(), set_);
    ws_ = std::make_unique<GraspWorkspace>(*checker_);
    for (std::size_t g = 0; g < set_.grasps.size(); ++g)
      if (set_.grasps[g].id == "aligned_194") g194_ = int(g);
    ASSERT_GE(g194_, 0);
    X0_ = toolFacingCard({0, 0.15, 0}) * set_.grasps[std::size_t(g194_)].grasp_pose.inverse();
    Rng rng(21);
    const auto left = checkAtPose(*checker_, *ws_, 0, g194_, X0_, rng);
    ASSERT_TRUE(left.feasible) << left.hit.str();
    // The robot with the left arm on its grasp, its gripper closed on the ring.
    held_.q = checker_->homeVariables();
    robot::Workspace w(checker_->model());
    w.q = held_.q;
    robot::setArm(checker_->model(), 0, left.q, w);
    robot::setGripperOpening(checker_->model(), 0, set_.grasps[std::size_t(g194_)].opening, w);
    held_.q = w.q;
    held_.holding = robot::HoldingArms::of(0);
  }
  int g194_ = -1;
  Configuration X0_;
  RobotContext held_;
};

TEST_F(HandOff, TheOtherArmCannotTakeTheGraspTheHoldingArmOccupies) {
  // The right arm alone (the left at home) can take aligned_194 here ...
  Rng rng(22);
  const auto alone = checkAtPose(*checker_, *ws_, 1, g194_, X0_, rng);
  ASSERT_TRUE(alone.feasible) << toString(alone.reason) << " " << alone.hit.str();
  // ... but not while the left gripper is on it: two grippers at one tool pose.
  Rng rng2(22);
  const auto both = checkAtPose(*checker_, *ws_, 1, g194_, X0_, rng2, held_);
  EXPECT_FALSE(both.feasible);
  EXPECT_EQ(both.reason, Stop::kCollision);
  const bool lr = both.hit.a.rfind("l_", 0) == 0 && both.hit.b.rfind("r_", 0) == 0;
  const bool rl = both.hit.a.rfind("r_", 0) == 0 && both.hit.b.rfind("l_", 0) == 0;
  EXPECT_TRUE(lr || rl) << both.hit.str();
}

TEST_F(HandOff, BothArmsHoldTheRingAtAHandOff) {
  // Some grasp of the right arm elsewhere on the ring is feasible while the left
  // arm holds it: both tools then sit at their grasp poses on the same object pose.
  const auto& model = checker_->model();
  int found = -1;
  robot::ArmVector qR;
  for (int g : set_.forArm("right")) {
    if (g == g194_) continue;
    Rng rng(zoneSeed(1, 0, 1, g));
    const auto f = checkAtPose(*checker_, *ws_, 1, g, X0_, rng, held_);
    if (f.feasible) {
      found = g;
      qR = f.q;
      break;
    }
  }
  ASSERT_GE(found, 0) << "no right-arm grasp feasible while the left arm holds the ring";
  robot::Workspace w(model);
  w.q = held_.q;
  robot::setArm(model, 1, qR, w);
  robot::updateKinematics(model, checker_->robotPose(), w);
  const Configuration tool_L = w.X_WL[std::size_t(model.arm(0).tip_link)].configuration();
  const Configuration tool_R = w.X_WL[std::size_t(model.arm(1).tip_link)].configuration();
  EXPECT_LT((tool_L.p - (X0_ * set_.grasps[std::size_t(g194_)].grasp_pose).p).norm(), 1e-4);
  EXPECT_LT((tool_R.p - (X0_ * set_.grasps[std::size_t(found)].grasp_pose).p).norm(), 1e-4);
  EXPECT_GT((tool_L.p - tool_R.p).norm(), 0.02);  // two places on the ring
}

// ---- straight tool lines: approach and retreat --------------------------------------

TEST_F(Feasibility, TheRetreatOfAFreeGraspRunsItsWholeLength) {
  Rng rng(31);
  const Configuration X0 = objectFor(toolFacingCard({0, 0.15, 0}));
  const auto at = checkAtPose(*checker_, *ws_, 0, 0, X0, rng);
  ASSERT_TRUE(at.feasible);
  const auto r = followToolLine(*checker_, *ws_, 0, 0, X0, at.q, ToolLine::kRetreat, rng);
  EXPECT_EQ(r.status, LineStatus::kOk) << toString(r.status) << " " << r.hit.str();
  const auto& t = set_.grasps[0].post_grasp_retreat;
  EXPECT_DOUBLE_EQ(r.distance, t.desired_distance);
  // One state per resolution step, the grasp first.
  ASSERT_EQ(r.waypoints.size(), std::size_t(std::ceil(t.desired_distance / checker_->resolution())) + 1);
  EXPECT_EQ(r.waypoints.front(), at.q);
  // The last state puts the tool desired_distance along the direction (tool frame).
  const auto& chain = checker_->model().arm(0).chain;
  const Configuration X_BT = checker_->toolTarget(0, 0, X0);
  const Eigen::Vector3d expected = X_BT.p + X_BT.q * (t.desired_distance * t.direction);
  EXPECT_LT((chain.pose(r.waypoints.back()).p - expected).norm(), 1e-4);
  // The approach of this grasp is the same line walked the other way: ordered
  // pre-grasp first, the grasp last.
  const auto a = followToolLine(*checker_, *ws_, 0, 0, X0, at.q, ToolLine::kApproach, rng);
  EXPECT_EQ(a.status, LineStatus::kOk);
  EXPECT_EQ(a.waypoints.back(), at.q);
}

TEST(ToolLine, AnApproachBlockedByABoxStopsAtTheBox) {
  // aligned_194 with the tool facing the card 15 cm in front of it (tool x = world
  // -y, y = world +z, z = world -x), approached sideways along the tool's +z: the
  // pre-grasp lies at world +x. The palm box spans +-0.025 m along tool z (URDF:
  // box 0.09 x 0.09 x 0.05), the open fingers +-0.01 m, so walking out from the
  // grasp the palm's +x face (world x = 0.025) meets a wall whose face is at
  // x = 0.025 + D after D. The wall spans world y 0.16..0.26, beside the palm
  // (tool x -0.135..-0.045, world y 0.195..0.285) and short of the wrist (y 0.29+).
  const auto& b = test::Bundled::get();
  GraspSet set = test::subset(b.robot.grasps, {"aligned_194"});
  set.grasps[0].pre_grasp_approach = {Eigen::Vector3d::UnitZ(), 0.05, 0.01};
  const double D = 0.02;
  collision::CollisionWorld world = b.puzzle.scene.world();
  world.addFixed("wall", geometry::Shape::box(Vector3d(0.02, 0.10, 0.12)),
                 Configuration(Vector3d(0.025 + D + 0.01, 0.21, 0.0), Eigen::Quaterniond::Identity()), true);
  const GraspChecker checker(b.robot.model, b.robot.X_WR, world, set);
  GraspWorkspace ws(checker);
  Rng rng(41);
  const Configuration X0 = toolFacingCard({0, 0.15, 0}) * set.grasps[0].grasp_pose.inverse();
  const auto at = checkAtPose(checker, ws, 0, 0, X0, rng);
  ASSERT_TRUE(at.feasible) << at.hit.str();
  const auto r = followToolLine(checker, ws, 0, 0, X0, at.q, ToolLine::kApproach, rng);
  EXPECT_EQ(r.status, LineStatus::kCollision) << toString(r.status);
  EXPECT_EQ(r.hit.a, "l_gripper_palm_link");
  EXPECT_EQ(r.hit.b, "wall");
  EXPECT_NEAR(r.distance, D, checker.resolution() + 1e-6);
  EXPECT_TRUE(r.acceptable());  // 20 mm free, 10 mm needed
  // Ordered as the motion: the furthest free state first, the grasp last.
  EXPECT_EQ(r.waypoints.back(), at.q);
  // Without the wall, the line is free.
  const GraspChecker free_checker(b.robot.model, b.robot.X_WR, b.puzzle.scene.world(), set);
  GraspWorkspace ws2(free_checker);
  const auto f = followToolLine(free_checker, ws2, 0, 0, X0, at.q, ToolLine::kApproach, rng);
  EXPECT_EQ(f.status, LineStatus::kOk) << toString(f.status) << " " << f.hit.str();
  EXPECT_DOUBLE_EQ(f.distance, 0.05);
}

// ---- IK jump vs no IK, on the 6-DOF test arm --------------------------------------

class TestArm : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::filesystem::path pkg = std::filesystem::path(REGRIP_TEST_DATA) / "robot" / "ros_pkg";
    robot::LoadOptions opts;
    opts.package_path = {pkg};
    model_ = robot::RobotModel::load(pkg / "test_arm_description" / "urdf" / "test_arm.urdf",
                                     pkg / "test_arm_description" / "config" / "groups.yaml", opts);
    // No scene: the held object, a 1 cm cube at the tool frame (clear of link6,
    // which ends 4 cm behind it).
    world_ = std::make_unique<collision::CollisionWorld>(Metric(0.05), 0.0005);
    world_->setMovable("block", geometry::Shape::box(Vector3d::Constant(0.01)));
    GraspSet set;
    set.object = "block";
    Grasp at_tool;  // the tool frame at the object's origin, for every arm
    at_tool.id = "at_tool";
    set.grasps.push_back(at_tool);
    checker_ = std::make_unique<GraspChecker>(model_, Configuration(), *world_, set);
    ws_ = std::make_unique<GraspWorkspace>(*checker_);
  }
  // The object path: the tool at FK(q) for q along the given joint vectors (grasp = identity).
  std::vector<Configuration> objectPath(const std::vector<robot::ArmVector>& qs) const {
    std::vector<Configuration> p;
    for (const auto& q : qs) p.push_back(model_->arm(0).chain.pose(q));
    return p;
  }
  std::shared_ptr<const robot::RobotModel> model_;
  std::unique_ptr<collision::CollisionWorld> world_;
  std::unique_ptr<GraspChecker> checker_;
  std::unique_ptr<GraspWorkspace> ws_;
};

TEST_F(TestArm, TurningTheForearmPastItsLimitIsAnIkJump) {
  // j4 (forearm roll, limited to +-3 rad) turned from 2.6 to 3.4 rad, the rest at
  // home: the tool poses past 3 rad are out of the tracked branch's limits, but the
  // other wrist branch (j4 about pi lower, j5 and j6 compensating) reaches them.
  // The arm is non-redundant, so tracking cannot slide around the limit.
  robot::ArmVector q = model_->arm(0).home;
  std::vector<robot::ArmVector> qs;
  for (int k = 0; k <= 80; ++k) {
    q[3] = 2.6 + 0.01 * k;
    qs.push_back(q);
  }
  const auto path = objectPath(qs);
  std::vector<Configuration> to_limit(path.begin(), path.begin() + 41);  // j4 = 3.0 at point 40
  const double d_limit = pathLength(checker_->metric(), to_limit);
  Rng rng(51);
  const auto r = followPath(*checker_, *ws_, 0, 0, path, 0.0, qs[0], rng);
  EXPECT_EQ(r.stop, Stop::kIkJump) << toString(r.stop) << " " << r.hit.str();
  EXPECT_NEAR(r.distance, d_limit, 2 * checker_->resolution());
}

TEST_F(TestArm, MovingTheToolOutOfReachIsNoIk) {
  // The arm is planar from j2 on (links of 0.3 m and 0.3 m to the wrist centre,
  // the tool 0.1 m beyond it): the wrist centre stays within 0.6 m of j2's centre
  // (0.15 m above the base). The tool moved radially away from j2 with its
  // orientation kept runs out of reach after s* = 0.6 - |w0 - c|.
  const robot::ArmVector q0 = model_->arm(0).home;
  const auto& chain = model_->arm(0).chain;
  const Configuration T0 = chain.pose(q0);
  const Vector3d w0 = T0.p - 0.1 * (T0.q * Vector3d::UnitX());
  const Vector3d c(0, 0, 0.15);
  const Vector3d u = (w0 - c).normalized();
  const double s_star = 0.6 - (w0 - c).norm();
  ASSERT_GT(s_star, 0.02);  // 47 mm from home
  const std::vector<Configuration> path{T0, Configuration(T0.p + 0.5 * u, T0.q)};
  Rng rng(52);
  const auto r = followPath(*checker_, *ws_, 0, 0, path, 0.0, q0, rng);
  EXPECT_EQ(r.stop, Stop::kNoIk) << toString(r.stop) << " " << r.hit.str();
  EXPECT_LE(r.distance, s_star + 1e-6);
  EXPECT_GT(r.distance, s_star - 0.005);  // LM converges to the 1e-5 m tolerance close to the straight arm
}

}  // namespace
}  // namespace regrip::grasps
