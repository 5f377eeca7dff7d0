// The validator against a hand-built valid plan and corrupted copies of it, each
// caught with its reason (issue 9 item 5).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "plan/plan_fixture.hpp"
#include "regrip/collision/proximity.hpp"
#include "regrip/core/error.hpp"

namespace regrip::plan::test {
namespace {

const Plan& validPlan() {
  static const Plan p = buildHandoffPlan();
  return p;
}

ValidationReport check(const Plan& p) { return validatePlan(p, Setup::get().in); }

// First point of the stretch where `arm` holds alone after someone else held (the
// middle of the left arm's carry, for instance): helpers to find the phases.
int firstBothHold(const Plan& p) {
  return firstPoint(p, [](const PlanPoint& x) { return x.holding.size() == 2; });
}
int firstHold(const Plan& p) {
  return firstPoint(p, [](const PlanPoint& x) { return !x.holding.empty(); });
}

TEST(ValidatePlan, TheHandBuiltHandoffPlanIsValid) {
  const Plan& p = validPlan();
  const ValidationReport r = check(p);
  EXPECT_TRUE(r.valid) << r.str();
  // Sanity of the fixture itself: someone holds, both hold at the hand-off, and the
  // validator subdivided (more states than points).
  EXPECT_GT(firstHold(p), 0);
  EXPECT_GT(firstBothHold(p), firstHold(p));
  EXPECT_GT(r.states_checked, p.points.size());
}

TEST(ValidatePlan, AnApproachLoweredIntoTheStandIsARobotCollision) {
  // Lowered by 2 cm, the open fingers (z from -1 to +1 cm about the tool) pass
  // 1.6 cm below the stand's top (z = 0.784, the box's bottom is at 0.785), inside
  // its 8 cm footprint (fingers at y = 0.15 +- 3..4 cm).
  const Plan p = buildHandoffPlan({.approach_drop = 0.02, .strict = false});
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kRobotCollision) << r.str();
  ASSERT_EQ(r.bodies.size(), 2u);
  EXPECT_NE(r.bodies[0].find("l_gripper_"), std::string::npos) << r.str();
  EXPECT_EQ(r.bodies[1], "start_stand");
  // During the approach, before the grasp.
  EXPECT_LT(r.point, firstHold(p));
}

TEST(ValidatePlan, APalmLoweredOntoTheHeldBoxIsARobotObjectCollision) {
  // Lowered by 4 cm, the right palm's front face (45 mm behind the tool, which is
  // meant to be at the box's centre) reaches 5 mm below the box's top face; the open
  // fingers (+-3..4 cm along x) pass beside the 3 cm box.
  // Moved 1 cm away from the left palm: the two palms' side faces would be flush (both
  // 45 mm from the box's centre), and which of palm-palm or palm-box is met first then
  // turns on IK's last micrometres.
  const Plan p = buildHandoffPlan({.right_drop = 0.04, .right_away = 0.01, .strict = false});
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kRobotObject) << r.str();
  EXPECT_EQ(r.bodies, (std::vector<std::string>{"r_gripper_palm_link", "box"}));
  EXPECT_LT(r.point, firstBothHold(p));
}

TEST(ValidatePlan, OnlyTheHoldingArmsFingersMayTouchTheObject) {
  // One point: the left arm at its grasp from the valid plan, holding with a grasp
  // 4 cm deeper than `side`: the tool 4 cm beyond the box's centre puts the palm's
  // front face (45 mm behind the tool) 1 cm into the box. The fingers overlap the box
  // too, and are allowed to.
  const Plan& valid = validPlan();
  const int k = firstHold(valid);
  ValidationInputs in = Setup::get().in;
  const Configuration deep(Eigen::Vector3d(0.04, 0, 0), Eigen::Quaterniond::Identity());
  in.grasps["side_deep"] = deep;
  in.grasp_openings["side_deep"] = in.grasp_openings.at("side");
  in.touch_max_depth = 1.0;  // the fingers sink into the box at this grasp: not what this test is about
  Plan p = valid;
  p.points = {valid.points[k]};
  p.segments.clear();
  const auto& model = *Setup::get().pr.model;
  robot::Workspace ws(model);
  ws.q = p.points[0].positions;
  robot::updateKinematics(model, in.X_WR, ws);
  p.points[0].object = ws.X_WL[model.arm(model.armIndex("left")).tip_link].configuration() * deep.inverse();
  p.points[0].holding = {{"left", "side_deep"}};
  ValidationReport r = validatePlan(p, in);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kRobotObject) << r.str();
  EXPECT_EQ(r.bodies, (std::vector<std::string>{"l_gripper_palm_link", "box"}));
  // With the `side` grasp (tool at the centre) the same arm holds the box without a
  // collision: what is left is that a plan may not end holding.
  p.points[0] = valid.points[k];
  r = validatePlan(p, in);
  EXPECT_EQ(r.kind, ViolationKind::kEndsHolding) << r.str();
}

// A body the old sampling could not see: the validator used to check states no joint
// more than 0.01 rad apart. For a 0.255 rad turn of the left shoulder pan at home
// (26 such states), a cube of 0.1 mm is placed on the surface of a link at a state
// half-way between two of them, farther than 5x the clearance from every link at all 27
// sampled states (as the grazes of 0.05-0.17 mm that issue 18 found).
// The certified check must find it; 1 m above it must not.
TEST(ValidatePlan, ABodyPassedBetweenTwoSampledStatesIsFound) {
  const test::Setup& s = test::Setup::get();
  const auto& model = *s.pr.model;
  Plan p = validPlan();
  PlanPoint a = p.points[0], b = a;
  b.positions[model.joints()[model.jointIndex("l_shoulder_pan_joint")].variable] -= 0.255;
  b.time_from_start = 1.0;
  p.points = {a, b};
  p.segments.clear();
  const int n = 26;
  robot::Workspace ws(model);
  auto stateAt = [&](double t) {
    ws.q = a.positions + t * (b.positions - a.positions);
    robot::updateKinematics(model, s.in.X_WR, ws);
  };
  const collision::CollisionShape cube(geometry::Shape::box(Eigen::Vector3d::Constant(1e-4)));
  // The cube's least distance to any link (0 when it overlaps one).
  auto nearestLink = [&](const Eigen::Vector3d& c) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t l = 0; l < model.links().size(); ++l)
      for (const auto& g : model.links()[l].collision)
        d = std::min(d, collision::proximity(*g.fcl, (ws.X_WL[l] * robot::Frame(g.X_LG)).configuration(), cube,
                                             Configuration(c, Eigen::Quaterniond::Identity()))
                            .distance);
    return d;
  };
  std::optional<Eigen::Vector3d> found;
  for (int j = 0; j < n && !found; ++j) {
    stateAt((j + 0.5) / n);
    std::vector<Eigen::Vector3d> candidates;
    for (int l : model.arm(model.armIndex("left")).moved_links)
      for (const auto& g : model.links()[l].collision)
        for (const auto& v : g.mesh->vertices) {
          const robot::Frame X = ws.X_WL[l] * robot::Frame(g.X_LG);
          candidates.push_back(X.p + X.R * v);
        }
    for (const auto& c : candidates) {
      stateAt((j + 0.5) / n);
      if (nearestLink(c) > 0) continue;
      bool clear = true;  // 5x the clearance from every link at every sampled state
      for (int k = 0; k <= n && clear; ++k) {
        stateAt(double(k) / n);
        clear = nearestLink(c) > 5 * collision::CertifyParams{}.clearance;
      }
      if (clear) {
        found = c;
        break;
      }
    }
  }
  ASSERT_TRUE(found.has_value()) << "no point swept between two samples: the test robot moves too little";
  ValidationInputs in = s.in;
  in.goal = in.start;  // nobody holds: the box stays at its start
  collision::CollisionWorld world = *in.world;
  world.addFixed("needle", geometry::Shape::box(Eigen::Vector3d::Constant(1e-4)),
                 Configuration(*found, Eigen::Quaterniond::Identity()), true);
  in.world = &world;
  const ValidationReport r = validatePlan(p, in);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kRobotCollision) << r.str();
  EXPECT_EQ(r.bodies.back(), "needle");
  // Control: the same cube 1 m above, out of the robot's reach.
  collision::CollisionWorld clear = *s.in.world;
  clear.addFixed("needle", geometry::Shape::box(Eigen::Vector3d::Constant(1e-4)),
                 Configuration(*found + Eigen::Vector3d::UnitZ(), Eigen::Quaterniond::Identity()), true);
  in.world = &clear;
  const ValidationReport ok = validatePlan(p, in);
  EXPECT_TRUE(ok.valid) << ok.str();
}

TEST(ValidatePlan, ALeftParkSweepingIntoTheRightGripperIsASelfCollision) {
  // Without swinging out first, the left arm's straight joint-space park from its
  // retreat pose (8 cm behind the box, the right gripper holding the box from above)
  // lifts its fingers into the right palm, which sits 4.5 to 13.5 cm above the box.
  const Plan p = buildHandoffPlan({.swing_out = false});
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kSelfCollision) << r.str();
  ASSERT_EQ(r.bodies.size(), 2u);
  EXPECT_EQ(r.bodies[0].rfind("l_gripper_", 0), 0u) << r.str();
  EXPECT_EQ(r.bodies[1], "r_gripper_palm_link");
}

TEST(ValidatePlan, AnUnheldObjectCreepingWithinTheStartToleranceIsCaught) {
  Plan p = validPlan();
  p.points[2].object.p.x() += 5e-5;  // 0.05 mm: within 0.1 mm of the start, but it moved
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kObjectMovedUnheld) << r.str();
  EXPECT_EQ(r.point, 2);
}

TEST(ValidatePlan, AnObjectInsideTheStandIsAnObjectCollision) {
  // One point, nobody holding, the box 1 cm lower than its start: its bottom face at
  // z = 0.775, 9 mm below the stand's top (0.784). Start and goal are put there so
  // that only the collision is wrong.
  Plan p = validPlan();
  p.points = {p.points[0]};
  p.segments.clear();
  ValidationInputs in = Setup::get().in;
  in.start.p.z() -= 0.01;
  in.goal = in.start;
  p.points[0].object = in.start;
  const ValidationReport r = validatePlan(p, in);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kObjectCollision) << r.str();
  EXPECT_EQ(r.bodies, (std::vector<std::string>{"box", "start_stand"}));
  // 12 mm higher (2 mm above its real start), the box floats 3 mm above the stand: valid.
  in.start.p.z() += 0.012;
  in.goal = in.start;
  p.points[0].object = in.start;
  const ValidationReport ok = validatePlan(p, in);
  EXPECT_TRUE(ok.valid) << ok.str();
}

TEST(ValidatePlan, AJointBeyondItsLimitIsCaught) {
  Plan p = validPlan();
  const auto& model = *Setup::get().pr.model;
  const int v = model.joints()[model.jointIndex("l_elbow_flex_joint")].variable;
  const robot::Joint& J = model.joints()[model.jointIndex("l_elbow_flex_joint")];
  p.points[0].positions[v] = J.upper + 0.01;  // 0.01 rad beyond its upper limit (straight arm)
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kJointLimit) << r.str();
  EXPECT_EQ(r.point, 0);
  EXPECT_EQ(r.bodies, std::vector<std::string>{"l_elbow_flex_joint"});
}

TEST(ValidatePlan, AnObjectTeleportWhileHeldIsCaught) {
  Plan p = validPlan();
  const int k = firstHold(p) + 10;  // mid-carry
  ASSERT_FALSE(p.points[k].holding.empty());
  p.points[k].object.p.z() += 0.05;
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kHoldMismatch) << r.str();
  EXPECT_EQ(r.point, k);
  EXPECT_DOUBLE_EQ(r.time_from_start, p.points[k].time_from_start);
}

TEST(ValidatePlan, AnObjectTeleportAtRestIsCaught) {
  Plan p = validPlan();
  p.points[1].object.p.x() += 0.01;  // before the first grasp
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kNotAtStart) << r.str();
  EXPECT_EQ(r.point, 1);
}

TEST(ValidatePlan, AHeldObjectDriftingByLessThanTheToleranceIsAccepted) {
  Plan p = validPlan();
  const int k = firstHold(p) + 10;
  p.points[k].object.p.z() += 5e-5;  // 0.05 mm < 0.1 mm
  const ValidationReport r = check(p);
  EXPECT_TRUE(r.valid) << r.str();
  p.points[k].object.p.z() += 1e-4;  // 0.15 mm
  EXPECT_EQ(check(p).kind, ViolationKind::kHoldMismatch);
}

TEST(ValidatePlan, TheObjectLetGoInMidAirIsCaught) {
  Plan p = validPlan();
  const int k = firstHold(p) + 10;
  p.points[k].holding.clear();
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kNotHeld) << r.str();
  EXPECT_EQ(r.point, k);
}

TEST(ValidatePlan, ASwitchWithoutBothArmsHoldingIsCaught) {
  Plan p = validPlan();
  const int k = firstBothHold(p);
  ASSERT_GT(k, 0);
  for (auto& pt : p.points)
    if (pt.holding.size() == 2) pt.holding.erase(pt.holding.begin());  // only the right arm
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kHandoffWithoutBoth) << r.str();
  EXPECT_EQ(r.point, k);
  EXPECT_EQ(r.bodies[0], "left");
  EXPECT_EQ(r.bodies[1], "right");
}

TEST(ValidatePlan, TimeStampsTooTightForTheVelocityLimitsAreCaught) {
  Plan p = validPlan();
  // The first stretch opens the left gripper at the minimum segment time or at its
  // finger's 0.2 m/s; transits run their slowest joint at its URDF limit: halving
  // every time stamp doubles every speed.
  // Twice as fast throughout: time stamps halved, velocities doubled. The first run
  // opens the left gripper (4 steps, 15 mm of finger travel) accelerating at its
  // 2 m/s^2; twice as fast its smooth-step ... peaks above the finger's 0.2 m/s.
  for (auto& pt : p.points) {
    pt.time_from_start *= 0.5;
    pt.velocities *= 2.0;
  }
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kVelocity) << r.str();
}

TEST(ValidatePlan, AStopWithoutBrakingIsAnAccelerationOverTheLimit) {
  // The first run opens the left gripper in 4 equal steps from rest. Stopping dead at
  // the end of its first step (velocity 0 there) makes that step a smooth step of the
  // same duration: 6 l / dt^2 with dt = 2 l / u1 and u1 = sqrt(2 A l) is 3 A, three
  // times the limit, while its speed (0.75 u1) stays under the finger's 0.2 m/s.
  Plan p = validPlan();
  ASSERT_GT(p.points[1].velocities.norm(), 0.0);
  p.points[1].velocities.setZero();
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kAcceleration) << r.str();
  EXPECT_EQ(r.point, 1);
  EXPECT_EQ(r.bodies, std::vector<std::string>{"l_gripper_l_finger_joint"});
}

TEST(ValidatePlan, AVelocityAcrossTheSegmentOrAPlanStartingInMotionIsCaught) {
  const auto& model = *Setup::get().pr.model;
  const int pan = model.joints()[model.jointIndex("r_shoulder_pan_joint")].variable;
  Plan p = validPlan();
  p.points[1].velocities[pan] = 0.01;  // the right arm does not move on this stretch
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kVelocity) << r.str();
  EXPECT_EQ(r.point, 1);
  EXPECT_NE(r.what.find("does not point along"), std::string::npos) << r.str();
  Plan q = validPlan();
  q.points[0].velocities = q.points[1].velocities;
  const ValidationReport rq = check(q);
  ASSERT_FALSE(rq.valid);
  EXPECT_EQ(rq.kind, ViolationKind::kVelocity) << rq.str();
  EXPECT_EQ(rq.point, 0);
}

TEST(ValidatePlan, AJointJumpIsCaught) {
  Plan p = validPlan();
  const auto& model = *Setup::get().pr.model;
  const int v = model.joints()[model.jointIndex("r_wrist_roll_joint")].variable;  // continuous: no limit, no speed
  p.points[3].positions[v] += 1.0;
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kJointJump) << r.str();
  EXPECT_EQ(r.point, 3);
}

TEST(ValidatePlan, TheObjectNotAtTheGoalAfterTheLastReleaseIsCaught) {
  const Plan& p = validPlan();
  ValidationInputs in = Setup::get().in;
  in.goal.p.y() += 0.01;  // the plan lets go of the box 1 cm from this goal
  const ValidationReport r = validatePlan(p, in);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kNotAtGoal) << r.str();
  const int last_hold =
      int(p.points.size()) - 1 -
      int(std::find_if(p.points.rbegin(), p.points.rend(), [](const PlanPoint& x) { return !x.holding.empty(); }) -
          p.points.rbegin());
  EXPECT_EQ(r.point, last_hold + 1);
}

TEST(ValidatePlan, APlanCutShortWhileHoldingEndsHolding) {
  // The valid plan stopped in the middle of the left arm's carry: every point and
  // stretch obeys the rules, but the robot would be left holding the box.
  Plan p = validPlan();
  const int cut = firstHold(p) + 10;
  ASSERT_FALSE(p.points[cut].holding.empty());
  p.points.resize(cut + 1);
  std::erase_if(p.segments, [&](const Segment& s) { return s.first >= cut; });
  for (auto& s : p.segments) s.last = std::min(s.last, cut);
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kEndsHolding) << r.str();
  EXPECT_EQ(r.point, cut);
}

TEST(ValidatePlan, AGripperStoppedShortOfTheGraspsOpeningDoesNotHold) {
  // The left gripper closes to 4 cm instead of the grasp's 3 cm: the plan still says
  // it holds from the end of the close on.
  const Plan p = buildHandoffPlan({.left_close = 0.04});
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kGripperNotClosed) << r.str();
  EXPECT_EQ(r.point, firstHold(p));
  EXPECT_EQ(r.bodies, (std::vector<std::string>{"left", "side"}));
}

// The hand-off plan whose left gripper closes to `opening` on the 3 cm box, checked
// against a grasp set that says "side" closes to that opening too.
ValidationReport closedTo(double opening) {
  const Plan p = buildHandoffPlan({.left_close = opening});
  ValidationInputs in = Setup::get().in;
  in.grasp_openings["side"] = opening;
  return validatePlan(p, in);
}

TEST(ValidatePlan, FingersThatNeverReachTheObjectDoNotHold) {
  // A grasp set that says "side" closes to 4 cm on the 3 cm box, and a plan that
  // does so: the gripper is where the grasp says, but each finger stays 5 mm off
  // its face, more than the set's 0.5 mm touch gap.
  const ValidationReport r = closedTo(0.04);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kTouch) << r.str();
  EXPECT_EQ(r.point, firstHold(buildHandoffPlan({.left_close = 0.04})));
  EXPECT_NE(r.what.find("mm from the object"), std::string::npos) << r.str();
  EXPECT_EQ(r.bodies.back(), "box");
}

TEST(ValidatePlan, FingersClosedThroughTheObjectDoNotHold) {
  // Closed to 2.2 cm on the 3 cm box (and a set that says so), each finger sinks
  // 4 mm into its face, more than the set's 1.5 mm.
  const ValidationReport r = closedTo(0.022);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kTouch) << r.str();
  EXPECT_EQ(r.point, firstHold(buildHandoffPlan({.left_close = 0.022})));
  EXPECT_NE(r.what.find("sinks"), std::string::npos) << r.str();
}

TEST(ValidatePlan, HowDeepAFingerSankIsTheTranslationThatFreesIt) {
  // Closed to 2.6 cm on the 3 cm box, each finger is 2 mm into its face: it must
  // open by 2 mm to be clear, and that is the depth reported (to the bisection's 1 um).
  const ValidationReport r = closedTo(0.026);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kTouch) << r.str();
  const auto at = r.what.find("sinks ");
  ASSERT_NE(at, std::string::npos) << r.str();
  EXPECT_NEAR(std::stod(r.what.substr(at + 6)), 2.0, 0.01) << r.str();
}

TEST(ValidatePlan, AFingerSunkWithinTheToleranceHolds) {
  // Closed to 2.8 cm: 1 mm into each face, within the set's 1.5 mm.
  const ValidationReport r = closedTo(0.028);
  EXPECT_TRUE(r.valid) << r.str();
}

TEST(ValidatePlan, AGripperMovingWhileItsArmHoldsIsCaught) {
  // Mid-carry the left fingers open by 1 mm and close again, the plan still holding.
  Plan p = validPlan();
  const int k = firstHold(p) + 10;
  const int g = Setup::get().pr.model->arm(Setup::get().pr.model->armIndex("left")).gripper_variable;
  ASSERT_FALSE(p.points[k].holding.empty());
  ASSERT_FALSE(p.points[k + 1].holding.empty());
  p.points[k].positions[g] += 0.001 * Setup::get().pr.model->arm(Setup::get().pr.model->armIndex("left")).joint_per_opening;
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  // At point k the opening already differs from the grasp's: the point rule speaks first.
  EXPECT_EQ(r.kind, ViolationKind::kGripperNotClosed) << r.str();
  EXPECT_EQ(r.point, k);
  // An arm that moves as its gripper closes on the object: the shoulder pan turned
  // by 1 mrad at the three points before the hold begins, back at the hold.
  Plan q = validPlan();
  const int h = firstHold(q);
  const int v = Setup::get().pr.model->arm(Setup::get().pr.model->armIndex("left")).variables[0];
  for (int i = h - 3; i < h; ++i) q.points[i].positions[v] += 1e-3;
  // The shifted points no longer fit their velocities: the motion rules are relaxed
  // here so that the gripper rule is what speaks.
  ValidationParams relaxed;
  relaxed.velocity_tolerance = 1e9;
  const ValidationReport rq = validatePlan(q, Setup::get().in, relaxed);
  ASSERT_FALSE(rq.valid);
  EXPECT_EQ(rq.kind, ViolationKind::kGripperMotion) << rq.str();
  EXPECT_EQ(rq.point, h);
}

TEST(ValidatePlan, TimeThatDoesNotAdvanceIsCaught) {
  Plan p = validPlan();
  p.points[5].time_from_start = p.points[4].time_from_start;
  const ValidationReport r = check(p);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.kind, ViolationKind::kTime) << r.str();
  EXPECT_EQ(r.point, 5);
  Plan back = validPlan();
  back.points[5].time_from_start = back.points[4].time_from_start - 0.1;
  EXPECT_EQ(check(back).kind, ViolationKind::kTime);
}

TEST(ValidatePlan, APlanForAnotherSceneIsBadInput) {
  Plan p = validPlan();
  p.puzzle.geometry_hash = "0123456789abcdef";
  EXPECT_THROW((void)check(p), InputError);
  Plan q = validPlan();
  q.points[5].holding.push_back({"left", "no_such_grasp"});
  try {
    (void)check(q);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "points[5].holding[0].grasp");
  }
}

int run(const std::string& args) {
  const int rc = std::system((std::string(REGRIP_BINARY) + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Runs the CLI and returns its exit status and standard output.
std::pair<int, std::string> capture(const std::string& args) {
  FILE* f = popen((std::string(REGRIP_BINARY) + " " + args + " 2>/dev/null").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, f)) out.append(buf, n);
  const int rc = pclose(f);
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, out};
}

TEST(ValidatePlanCli, ExitStatusIsZeroForValidOneForInvalidTwoForBadInput) {
  const auto dir = std::filesystem::temp_directory_path() / "regrip_plan_cli_test";
  std::filesystem::create_directories(dir);
  const std::string puzzle = "--puzzle " + puzzleDir().string() + " ";
  writePlan(validPlan(), dir / "valid.json");
  EXPECT_EQ(run("plan validate " + puzzle + (dir / "valid.json").string()), 0);
  Plan bad = validPlan();
  const int k = firstHold(bad) + 10;
  bad.points[k].holding.clear();
  writePlan(bad, dir / "let_go.json");
  const auto [rc, out] = capture("plan validate " + puzzle + (dir / "let_go.json").string() + " --json");
  EXPECT_EQ(rc, 1);
  const auto j = nlohmann::json::parse(out);
  EXPECT_FALSE(j["valid"].get<bool>());
  EXPECT_EQ(j["violation"]["kind"], "not_held");
  EXPECT_EQ(j["violation"]["point"], k);
  EXPECT_DOUBLE_EQ(j["violation"]["time_from_start"].get<double>(), bad.points[k].time_from_start);
  EXPECT_EQ(j["violation"]["bodies"], nlohmann::json::array({"box"}));
  const auto [rc_text, report] = capture("plan validate " + puzzle + (dir / "let_go.json").string());
  EXPECT_EQ(rc_text, 1);
  EXPECT_NE(report.find("not_held"), std::string::npos) << report;
  // Truncated: the first half of the valid file.
  std::string text;
  {
    std::ifstream in(dir / "valid.json");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir / "truncated.json") << text.substr(0, text.size() / 2);
  EXPECT_EQ(run("plan validate " + puzzle + (dir / "truncated.json").string()), 2);
  EXPECT_EQ(run("plan validate " + puzzle + (dir / "missing.json").string()), 2);
  // The valid plan against the bundled ring_card puzzle: another scene.
  EXPECT_EQ(run("plan validate " + (dir / "valid.json").string()), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace regrip::plan::test
