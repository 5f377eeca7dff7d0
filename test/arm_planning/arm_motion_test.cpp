// The arm planner against a mock validity: forbidden boxes in the (shoulder pan,
// elbow flex) coordinates of the PR2's left arm. Expected outcomes follow from the
// boxes' geometry: a box across the straight line forces a detour, a closed wall
// around the goal makes it unreachable, a free line needs no planner.
#include "regrip/arm_planning/arm_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "joint_box_validity.hpp"
#include "regrip/core/error.hpp"

namespace regrip::arm_planning {

// Readable gtest messages for the result's enums (found by argument-dependent lookup).
void PrintTo(ArmMotionStatus s, std::ostream* os) { *os << toString(s); }
void PrintTo(ArmMotionMethod m, std::ostream* os) {
  *os << (m == ArmMotionMethod::kStraight ? "straight" : m == ArmMotionMethod::kPlanned ? "planned" : "none");
}

namespace {

using test::ForbiddenBoxes;
using test::JointBox;
using test::pr2;

constexpr int kArm = 0;  // left
// Shoulder pan, lift, upper-arm roll, elbow flex, forearm roll (continuous), wrist
// flex, wrist roll (continuous). The goal's wrist roll, 4 rad, is beyond pi.
const robot::ArmVector kStart = (robot::ArmVector() << 0.0, 0.2, 0.5, -1.0, 0.3, -0.8, 0.5).finished();
const robot::ArmVector kGoal = (robot::ArmVector() << 1.6, 0.6, 1.2, -1.0, 2.5, -0.4, 4.0).finished();
// Across the straight line (elbow constant at -1.0, pan from 0 to 1.6); the pan
// and elbow ranges leave room below (-2.32..-1.6) and above (-0.4..0) it.
const JointBox kBox{0.6, 1.0, -1.6, -0.4};

class ArmMotionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    q_start = pr2().defaultVariables();
    for (int i = 0; i < 7; ++i) q_start[arm().variables[i]] = kStart[i];
    // The rest of the robot away from its defaults, so that "unchanged" means
    // "as in the start", not "as in defaultVariables()".
    const robot::Arm& other = pr2().arm(1);
    for (int i = 0; i < 7; ++i) q_start[other.variables[i]] = -0.1 * (i + 1);
    q_start[arm().gripper_variable] = 0.01;
    q_start[other.gripper_variable] = 0.02;
    q_goal = q_start;
    for (int i = 0; i < 7; ++i) q_goal[arm().variables[i]] = kGoal[i];
    boxes.a = arm().variables[0];
    boxes.b = arm().variables[3];
    params.resolution = 0.05;
    params.time_budget_s = 120;  // a guard far above any expected run: results come from the check budget
    test::seedOmpl(1);           // every test as if it ran alone (the tests are shown independent of order)
  }
  const robot::Arm& arm() const { return pr2().arm(kArm); }

  /// The whole contract of a solved motion, checked independently of the planner.
  void expectValidMotion(const ArmMotion& m, const ForbiddenBoxes& world) const {
    ASSERT_TRUE(m.solved()) << m.message;
    ASSERT_GE(m.waypoints.size(), 2u);
    EXPECT_TRUE(m.waypoints.front() == q_start);  // bit-exact endpoints
    EXPECT_TRUE(m.waypoints.back() == q_goal);
    const robot::KinematicChain& chain = arm().chain;
    for (const Eigen::VectorXd& q : m.waypoints) {
      for (int v = 0; v < pr2().variableCount(); ++v) {
        const auto& vars = arm().variables;
        if (std::find(vars.begin(), vars.end(), v) == vars.end()) {
          EXPECT_EQ(q[v], q_start[v]) << "joint " << v;
        }
      }
      for (int i = 0; i < 7; ++i) {
        const double x = q[arm().variables[i]];
        if (chain.joint(i).continuous) {  // the documented range: half a turn beyond start and goal
          EXPECT_GE(x, std::min(kStart[i], kGoal[i]) - std::numbers::pi);
          EXPECT_LE(x, std::max(kStart[i], kGoal[i]) + std::numbers::pi);
        } else {
          EXPECT_GE(x, chain.lower()[i] - 1e-9) << chain.joint(i).name;  // withinLimits' tolerance
          EXPECT_LE(x, chain.upper()[i] + 1e-9) << chain.joint(i).name;
        }
      }
    }
    // Every state of the densified path valid: the motion avoids the boxes.
    const auto dense = densifyJointPath(m.waypoints, params.resolution);
    for (std::size_t k = 0; k < dense.size(); ++k) ASSERT_TRUE(world.valid(dense[k])) << "state " << k;
  }

  Eigen::VectorXd q_start, q_goal;
  ForbiddenBoxes boxes;
  ArmMotionParams params;
};

TEST_F(ArmMotionTest, StraightMotionWhenFree) {
  params.resolution = 0.03125;  // 2^-5: the largest joint motion, 3.5 rad, is 112 steps exactly
  const ArmMotion m = planArmMotion(pr2(), kArm, q_start, kGoal, boxes.callback(), params);
  expectValidMotion(m, boxes);
  EXPECT_EQ(m.method, ArmMotionMethod::kStraight);
  EXPECT_EQ(m.waypoints.size(), 2u);
  EXPECT_EQ(m.checks, 2u + 112u);  // start, goal, then the segment's 112 states
  EXPECT_EQ(boxes.calls, 114);
}

TEST_F(ArmMotionTest, BoxAcrossTheLineForcesADetour) {
  boxes.boxes = {kBox};
  ASSERT_FALSE(checkJointMotion(pr2(), kArm, q_start, q_goal, boxes.callback(), params.resolution).valid());
  const ArmMotion m = planArmMotion(pr2(), kArm, q_start, kGoal, boxes.callback(), params);
  expectValidMotion(m, boxes);
  EXPECT_EQ(m.method, ArmMotionMethod::kPlanned);
  EXPECT_EQ(m.shortcut, ArmShortcut::kKept);
  EXPECT_GE(m.waypoints.size(), 3u);
  for (std::size_t k = 0; k + 1 < m.waypoints.size(); ++k)
    EXPECT_TRUE(
        checkJointMotion(pr2(), kArm, m.waypoints[k], m.waypoints[k + 1], boxes.callback(), params.resolution).valid())
        << "segment " << k;
}

TEST_F(ArmMotionTest, WithoutShortcutStillValid) {
  boxes.boxes = {kBox};
  params.shortcut = false;
  const ArmMotion m = planArmMotion(pr2(), kArm, q_start, kGoal, boxes.callback(), params);
  expectValidMotion(m, boxes);
  EXPECT_EQ(m.shortcut, ArmShortcut::kNotRun);
}

class ArmMotionPlannerTest : public ArmMotionTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(ArmMotionPlannerTest, EveryPlannerFindsTheDetour) {
  boxes.boxes = {kBox};
  params.planner = GetParam();
  params.check_budget = 2'000'000;
  const ArmMotion m = planArmMotion(pr2(), kArm, q_start, kGoal, boxes.callback(), params);
  expectValidMotion(m, boxes);
  EXPECT_EQ(m.method, ArmMotionMethod::kPlanned);
}

INSTANTIATE_TEST_SUITE_P(Planners, ArmMotionPlannerTest, ::testing::ValuesIn(armPlannerNames()),
                         [](const auto& info) { return info.param; });

TEST_F(ArmMotionTest, StartOrGoalInsideTheBox) {
  boxes.boxes = {{-0.1, 0.1, -1.1, -0.9}};  // around the start's (pan, elbow) = (0, -1)
  ArmMotion m = planArmMotion(pr2(), kArm, q_start, kGoal, boxes.callback(), params);
  EXPECT_EQ(m.status, ArmMotionStatus::kStartInvalid);
  EXPECT_TRUE(m.waypoints.empty());
  boxes.boxes = {{1.5, 1.7, -1.1, -0.9}};  // around the goal's (1.6, -1)
  m = planArmMotion(pr2(), kArm, q_start, kGoal, boxes.callback(), params);
  EXPECT_EQ(m.status, ArmMotionStatus::kGoalInvalid);
  EXPECT_TRUE(m.waypoints.empty());
}

TEST_F(ArmMotionTest, StartOnItsLimitWithinTheTolerance) {
  // The elbow 1e-10 rad past its upper limit 0: within KinematicChain's 1e-9
  // tolerance, so a valid start. The line from (pan, elbow) = (0, 0) to (1.6, -1)
  // passes (0.8, -0.5), inside the box: the planner must accept this start.
  q_start[arm().variables[3]] = 1e-10;
  boxes.boxes = {kBox};
  const ArmMotion m = planArmMotion(pr2(), kArm, q_start, kGoal, boxes.callback(), params);
  expectValidMotion(m, boxes);
  EXPECT_EQ(m.method, ArmMotionMethod::kPlanned);
}

TEST_F(ArmMotionTest, StartOrGoalOutsideTheLimits) {
  robot::ArmVector far = kGoal;
  far[0] = 2.5;  // shoulder pan upper limit 2.285398
  EXPECT_EQ(planArmMotion(pr2(), kArm, q_start, far, boxes.callback(), params).status, ArmMotionStatus::kGoalInvalid);
  Eigen::VectorXd bad_start = q_start;
  bad_start[arm().variables[3]] = 0.2;  // elbow flex upper limit 0
  EXPECT_EQ(planArmMotion(pr2(), kArm, bad_start, kGoal, boxes.callback(), params).status,
            ArmMotionStatus::kStartInvalid);
}

TEST_F(ArmMotionTest, WalledInGoalEndsOnTheCheckBudget) {
  // A closed wall 0.15 rad thick (three resolution steps) around the goal's
  // (pan, elbow) = (1.6, -1.0): no joint-space path reaches it.
  boxes.boxes = {{1.2, 1.35, -1.4, -0.6}, {1.85, 2.0, -1.4, -0.6}, {1.2, 2.0, -1.4, -1.25}, {1.2, 2.0, -0.75, -0.6}};
  params.check_budget = 20000;
  const ArmMotion m = planArmMotion(pr2(), kArm, q_start, kGoal, boxes.callback(), params);
  EXPECT_EQ(m.status, ArmMotionStatus::kNoPath) << m.message;
  EXPECT_TRUE(m.waypoints.empty());
  EXPECT_GE(m.checks, 20000u);
  EXPECT_LT(m.checks, 40000u);  // stops soon after the budget, not at the 120 s guard
}

TEST_F(ArmMotionTest, TimeGuardsEndPlanningAndShortcutting) {
  // Guards of 1 ns have passed by the time the planner or the simplifier first asks:
  // the outcome does not depend on how fast this machine is.
  boxes.boxes = {kBox};
  params.time_budget_s = 1e-9;
  ArmMotion m = planArmMotion(pr2(), kArm, q_start, kGoal, boxes.callback(), params);
  EXPECT_EQ(m.status, ArmMotionStatus::kTimeout) << m.message;
  EXPECT_TRUE(m.waypoints.empty());
  params.time_budget_s = 120;
  params.simplify_time_s = 1e-9;  // a path, but no shortcut round
  m = planArmMotion(pr2(), kArm, q_start, kGoal, boxes.callback(), params);
  expectValidMotion(m, boxes);
  EXPECT_EQ(m.shortcut, ArmShortcut::kNoGain);
}

TEST_F(ArmMotionTest, CancelledBeforePlanning) {
  boxes.boxes = {kBox};
  const std::atomic<bool> cancel{true};
  const ArmMotion m = planArmMotion(pr2(), kArm, q_start, kGoal, boxes.callback(), params, &cancel);
  EXPECT_EQ(m.status, ArmMotionStatus::kCancelled);
  EXPECT_TRUE(m.waypoints.empty());
}

TEST(ArmMotionParams, Validate) {
  EXPECT_NO_THROW(ArmMotionParams{}.validate());
  ArmMotionParams p;
  p.planner = "FMT";
  try {
    p.validate();
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "planner");
  }
  p = {};
  p.resolution = 0;
  EXPECT_THROW(p.validate(), InputError);
  p = {};
  p.time_budget_s = std::nan("");
  EXPECT_THROW(p.validate(), InputError);
  p = {};
  p.check_budget = 0;
  EXPECT_THROW(p.validate(), InputError);
}

// ---- Determinism (arm_motion.hpp): OMPL's seed is process-wide. ----

std::string formatWaypoints(const ArmMotion& m) {
  std::ostringstream out;
  out.precision(17);
  for (const auto& q : m.waypoints) out << q.transpose() << "\n";
  return out.str();
}

/// The box problem, planned right after ompl::RNG::setSeed(seed).
std::string plannedAfterSeed(std::uint32_t seed) {
  test::seedOmpl(seed);
  ForbiddenBoxes boxes;
  boxes.a = pr2().arm(kArm).variables[0];
  boxes.b = pr2().arm(kArm).variables[3];
  boxes.boxes = {kBox};
  Eigen::VectorXd q = pr2().defaultVariables();
  for (int i = 0; i < 7; ++i) q[pr2().arm(kArm).variables[i]] = kStart[i];
  ArmMotionParams params;
  params.resolution = 0.05;
  params.time_budget_s = 120;
  const ArmMotion m = planArmMotion(pr2(), kArm, q, kGoal, boxes.callback(), params);
  EXPECT_TRUE(m.solved());
  return formatWaypoints(m);
}

// Child side of SameSeedSameWaypointsInFreshProcesses: when the parent sets the
// variable, the test binary prints the waypoints of its first planning and exits
// before any test runs (so the child is no test of its own).
const bool kRanAsChild = [] {
  const char* seed = std::getenv("REGRIP_ARM_PLANNING_SEED");
  if (!seed) return false;
  std::printf("<<<\n%s>>>\n", plannedAfterSeed(std::uint32_t(std::atoi(seed))).c_str());
  std::fflush(stdout);
  std::_Exit(0);
}();

std::string runChild(const std::filesystem::path& self, int seed) {
  const std::string cmd = "REGRIP_ARM_PLANNING_SEED=" + std::to_string(seed) + " '" + self.string() + "' 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return {};
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  EXPECT_EQ(pclose(pipe), 0);
  const auto a = out.find("<<<\n"), b = out.find(">>>");
  return a == std::string::npos || b == std::string::npos ? std::string() : out.substr(a + 4, b - a - 4);
}

TEST(ArmMotionSeed, SameSeedSameWaypointsInFreshProcesses) {
  const auto self = std::filesystem::read_symlink("/proc/self/exe");
  const std::string a = runChild(self, 5), b = runChild(self, 5), c = runChild(self, 6);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);  // the seed matters: the planner's path is random, not a fixed detour
}

TEST(ArmMotionSeed, ReseedingInOneProcessRepeatsTheResult) {
  // OMPL 1.5 re-seeds its seed generator on every setSeed (it logs an error once
  // RNGs exist; seedOmpl silences it): every RNG a call creates gets the same seed.
  const std::string a = plannedAfterSeed(9), b = plannedAfterSeed(9);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace regrip::arm_planning
