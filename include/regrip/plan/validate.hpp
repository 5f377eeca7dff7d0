#pragma once
// The independent plan validator (docs/architecture.md, "regrip solve"; "Validator
// independence"). It re-derives everything from the plan, the robot model's forward
// kinematics and the collision world's bodies, calling FCL directly: it never uses
// the search's feasibility code or RobotCollisionChecker, so a bug there cannot hide
// itself here. What it checks, and at which resolution, is in docs/formats.md
// ("Plan validation").
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "regrip/collision/certified_motion.hpp"
#include "regrip/collision/world.hpp"
#include "regrip/core/configuration.hpp"
#include "regrip/plan/identity.hpp"
#include "regrip/plan/plan.hpp"
#include "regrip/robot/model.hpp"

namespace regrip::plan {

/// What the validator needs besides the plan: all of it read from the puzzle by
/// the caller (the CLI), none of it computed by a planner.
struct ValidationInputs {
  std::shared_ptr<const robot::RobotModel> model;
  Configuration X_WR;                                ///< the robot's root link in the world
  const collision::CollisionWorld* world = nullptr;  ///< scene + the problem's obstacles; movable body = the object
  Configuration start, goal;                         ///< the problem's object poses
  /// Grasp id -> X_OT, the tool frame in the object's frame (grasp set's grasp_pose).
  std::map<std::string, Configuration> grasps;
  /// Grasp id -> its closed finger opening [m] (grasp set's grasp_posture): an arm
  /// holds only with its gripper there. A grasp missing here is bad input.
  std::map<std::string, double> grasp_openings;
  /// The grasp set's touch tolerance (grasps.yaml `touch`): where a hold begins, every
  /// fingertip is at most max_gap from the object and sinks at most max_depth [m].
  double touch_max_gap = 0.0005, touch_max_depth = 0.0015;
  /// What was loaded (scene, problem, robot file, grasp set): a plan made with
  /// anything else is refused (checkPlanIdentity; manipulation::validationInputs fills it).
  PlanIdentityInputs identity;
};

struct ValidationParams {
  /// Collisions are certified between points, not sampled (collision/certified_motion.hpp;
  /// docs/collision.md): bodies closer than certify.clearance at a checked state collide.
  collision::CertifyParams certify;
  /// No joint may move more than this between two consecutive points [rad or m]: a
  /// larger step is a jump (an IK branch flip, a missing stretch of the trajectory).
  double max_joint_jump = 0.5;
  /// Held object: |p_WO - p(X_WT * X_OT^-1)| and the rotation angle between them.
  double hold_position_tolerance = 1e-4;        ///< [m] (0.1 mm)
  double hold_angle_tolerance = M_PI / 1800.0;  ///< [rad] (0.1 degree)
  /// The object at the problem's start / goal: the same tolerances. While nobody
  /// holds it, consecutive poses differ by at most this [m] and [rad]: a resting
  /// object's pose is copied, not recomputed.
  double rest_tolerance = 1e-6;
  double limit_tolerance = 1e-9;     ///< on joint limits [rad or m]
  /// Relative, on the speed and acceleration limits: v <= (1 + tol) v_max.
  double velocity_tolerance = 1e-6;
  /// A velocity at most this is at rest [rad/s or m/s] (the plan's first and last
  /// points; the component of a velocity across its segment).
  double rest_velocity = 1e-9;
  /// A holding gripper's opening within this of its grasp's [m].
  double opening_tolerance = 1e-6;
  /// @throws std::logic_error on a non-positive value.
  void validate() const;
};

enum class ViolationKind {
  kNone,
  kObjectCollision,     ///< the object hits the scene or an obstacle (or leaves the workspace)
  kRobotCollision,      ///< a robot link hits the scene or an obstacle
  kSelfCollision,       ///< two robot links (arm against arm, or an arm against the torso)
  kRobotObject,         ///< a robot link hits the object (other than a holding arm's touch links)
  kJointLimit,          ///< a joint outside its limits
  kVelocity,            ///< a joint faster than its limit between two points, a velocity across the segment, a plan not starting or ending at rest
  kJointJump,           ///< a joint moves more than max_joint_jump between two points
  kNotAtStart,          ///< before the first grasp, the object is not at the problem's start
  kNotAtGoal,           ///< after the last release, the object is not at the problem's goal
  kNotHeld,             ///< between the first grasp and the last release nobody holds the object
  kHandoffWithoutBoth,  ///< the holder changes between two points without a point where both hold
  kRegrasp,             ///< an arm's grasp changes while it keeps holding
  kHoldMismatch,        ///< held, but the object is not at tool pose * grasp^-1
  kObjectMovedUnheld,   ///< the object moves while no arm holds it at both ends of a stretch
  kEndsHolding,         ///< the plan ends with an arm still holding the object
  kGripperNotClosed,    ///< an arm holds, but its gripper is not at the grasp's closed opening
  kTouch,               ///< where a hold begins, a fingertip is off the object or sunk into it
  kGripperMotion,       ///< an arm moves while its gripper closes or opens, or two holders move
  kTime,                ///< time stamps that do not increase
  kAcceleration,        ///< a joint's acceleration on the motion between two points over its limit
};
const char* toString(ViolationKind kind);

struct [[nodiscard]] ValidationReport {
  bool valid = true;
  /// The first violation (valid == false): where, what, which bodies.
  ViolationKind kind = ViolationKind::kNone;
  int point = -1;                   ///< the point it is at, or the end point of the stretch it is on
  double time_from_start = 0;       ///< [s]: the checked state's time (interpolated between points)
  std::string what;                 ///< one line for people
  std::vector<std::string> bodies;  ///< link, body or joint names involved
  std::size_t states_checked = 0;   ///< states at which distances were measured
  std::uint64_t distance_queries = 0;
  std::string str() const;
};

/// Checks the whole plan and reports its earliest violation: the rules at points
/// (joint limits, who holds, gripper closed, touch, start / goal, held pose) and on
/// stretches (hand-off, regrasp, object at rest, jump, velocity, time) in point
/// order, and collisions certified on every stretch before the first rule broken
/// (docs/formats.md, "Plan validation").
/// @throws InputError (file "" and the plan's field) when the plan does not fit the
/// inputs: another scene, problem, robot, placement or grasp set (checkPlanIdentity),
/// other joint names, an unknown arm or grasp id.
ValidationReport validatePlan(const Plan& plan, const ValidationInputs& inputs, const ValidationParams& params = {});

}  // namespace regrip::plan
