#pragma once
// Motion planning for one arm in its joint space, the rest of the robot fixed
// (docs/architecture.md, "regrip solve"; docs/arm_planning.md): the transit of a free arm to
// its pre-grasp, or of a released arm to its rest pose. First the straight joint
// motion; when that is blocked, an OMPL planner in the arm's joint space; then
// shortcutting, and every segment of the result re-checked at the resolution.
//
// Determinism: OMPL draws every random number from generators seeded from one
// process-wide seed (ompl::RNG::setSeed), which the caller sets once per process,
// before any planning. Each call creates its own planner, sampler and simplifier, so
// the same sequence of calls after the same seed gives the same waypoints, as long as
// no call ends on the wall-clock guards (time_budget_s, simplify_time_s) and the
// planner is not PRM (OMPL 1.5's PRM checks for a solution on a second thread, so
// when it stops depends on timing). The deterministic budget is check_budget.
#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "regrip/arm_planning/joint_motion.hpp"
#include "regrip/robot/kinematics.hpp"
#include "regrip/robot/model.hpp"

namespace regrip::arm_planning {

struct ArmMotionParams {
  /// OMPL geometric planner: "RRTConnect", "RRT", "BiTRRT", "PRM" or "KPIECE1".
  std::string planner = "RRTConnect";
  /// Wall-clock guard for the whole call [s]: reached while planning, the call
  /// ends with kTimeout; while shortcutting, shortcutting stops and the path so far
  /// is the result. A guard only: results that depend on it are not reproducible.
  double time_budget_s = 10.0;
  /// The deterministic budget: validity calls for the whole call. The planner
  /// stops when it is spent (kNoPath); shortcutting stops early and keeps the path
  /// it has; the final re-check of the result always runs (about path length /
  /// resolution calls more).
  std::uint64_t check_budget = 200000;
  /// Largest step of any single joint between two checked states [rad; m for a
  /// prismatic joint]. The default, 0.01 rad, moves a point 1 m from the axis by at
  /// most 1 cm, a fraction of the PR2 gripper's size.
  double resolution = 0.01;
  /// Shorten the planner's path with OMPL's PathSimplifier (reduceVertices,
  /// shortcutPath, collapseCloseVertices), in rounds until a round gains nothing.
  bool shortcut = true;
  /// Wall-clock guard for shortcutting [s], checked between rounds; the path so far
  /// is kept when it is reached. A guard, not a budget: with certified motions a round
  /// can take a second on a loaded machine, and a guard that binds makes the plan
  /// depend on timing (the rounds themselves end by at most 20, or a round gaining nothing).
  double simplify_time_s = 10.0;

  /// @throws InputError (field = the member's name) on an unknown planner or a
  ///         non-positive or non-finite budget or resolution.
  void validate() const;
};

/// The planners planArmMotion accepts, in the order docs/arm_planning.md lists them.
const std::vector<std::string>& armPlannerNames();

enum class ArmMotionStatus {
  kSolved,        ///< waypoints go from the start to the goal
  kStartInvalid,  ///< the start is outside the arm's joint limits or not valid
  kGoalInvalid,   ///< the goal is outside the arm's joint limits or not valid
  kNoPath,        ///< the planner spent check_budget (or gave up) without a path
  kTimeout,       ///< time_budget_s reached first
  kCancelled,     ///< the cancel flag was raised
};

const char* toString(ArmMotionStatus s);

/// How a solved motion was found.
enum class ArmMotionMethod {
  kNone,      ///< not solved
  kStraight,  ///< the straight joint motion was free: two waypoints
  kPlanned,   ///< OMPL planner, shortcut when params.shortcut
};

/// What shortcutting did to a planned motion.
enum class ArmShortcut {
  kNotRun,    ///< straight motion, shortcut off, or not solved
  kNoGain,    ///< the simplifier changed nothing (or had no budget left)
  kKept,      ///< the shortcut path passed re-validation and is the result
  kRejected,  ///< the shortcut path failed re-validation: the planner's own path is the result
};

struct [[nodiscard]] ArmMotion {
  ArmMotionStatus status = ArmMotionStatus::kNoPath;
  ArmMotionMethod method = ArmMotionMethod::kNone;
  /// Full joint vectors from q_robot_start (exactly) to the goal (exactly: the start
  /// with the arm's joints set to q_arm_goal); only the arm's chain joints change.
  /// Each consecutive pair is a valid straight joint motion at params.resolution.
  /// Empty unless solved.
  std::vector<Eigen::VectorXd> waypoints;
  double planning_s = 0;     ///< wall-clock time of the call [s]
  std::uint64_t checks = 0;  ///< validity calls made
  ArmShortcut shortcut = ArmShortcut::kNotRun;
  std::string message;  ///< why, when not solved
  bool solved() const { return status == ArmMotionStatus::kSolved; }
};

/// Plans arm `arm`'s motion from the full joint vector `q_robot_start` to the arm's
/// chain joints `q_arm_goal` (base to tip, first arm(arm).chain.dof() entries), every
/// other joint held at its start value.
///
/// Joint space: the chain's joints with the chain's limits. A continuous joint (no
/// limits) is planned without wrap-around, as the unwrapped angle, bounded to
/// [min(start, goal) - pi, max(start, goal) + pi]: half a turn of room beyond either
/// side, and the waypoints stay continuous in the joint value (no 2 pi jumps),
/// which the plan's time parametrization and validator need.
///
/// `validity` is called from this thread only; `cancel`, when given, is polled by the
/// planner and between shortcut rounds. `motion`, when given, decides every motion
/// -- the straight one, the planner's, shortcutting's and the final re-check --
/// instead of states at params.resolution: give a certified check
/// (robot::RobotCollisionChecker::certifyMotion) for motions a robot may run.
/// @throws std::logic_error on a bad arm index, a start vector of the wrong size, or
///         non-finite input; InputError from params.validate().
ArmMotion planArmMotion(const robot::RobotModel& model, int arm, const Eigen::VectorXd& q_robot_start,
                        const robot::ArmVector& q_arm_goal, const RobotStateValidity& validity,
                        const ArmMotionParams& params = {}, const std::atomic<bool>* cancel = nullptr,
                        const RobotMotionCheck& motion = nullptr);

}  // namespace regrip::arm_planning
