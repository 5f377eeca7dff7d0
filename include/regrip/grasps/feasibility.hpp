#pragma once
// Grasp feasibility (paper section III-B): a grasp g is feasible for an arm at an
// object pose when the arm has an IK solution for the tool pose X_WO * X_OT(g) and
// the robot then collides with nothing (fixed object, obstacles, itself and the
// other arm, the object except at the grasp's touch links); it is feasible along a
// trajectory when, moreover, the IK solution does not jump. followPath walks an
// object path at the scene's motion-check resolution with tracking IK and says how
// far the grasp can be used and why it stopped.
//
// Several arms at once (docs/robot.md, "Feasibility"): a RobotContext gives the
// rest of the robot, the other arms' joints and which of them hold the object, so
// a hand-off can be checked with both arms on the object, and followToolLine
// checks the straight approach to a grasp and the retreat from it
// (moveit_msgs/Grasp's pre_grasp_approach and post_grasp_retreat).
//
// A GraspChecker is immutable and shared by all threads; each thread has its own
// GraspWorkspace (docs/architecture.md, "Conventions").
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "regrip/collision/world.hpp"
#include "regrip/core/path.hpp"
#include "regrip/core/rng.hpp"
#include "regrip/grasps/grasp_set.hpp"
#include "regrip/robot/collision.hpp"
#include "regrip/robot/ik.hpp"
#include "regrip/robot/model.hpp"
#include "regrip/robot/workspace.hpp"

namespace regrip::grasps {

struct FeasibilityParams {
  robot::IkParams ik;  ///< cold solves at a pose, tracking along a path (max_joint_step is the jump bound)
  /// At a pose, IK solutions from this many cold solves (each with its own
  /// restarts) are tried until one is collision-free: a redundant arm has many.
  int collision_free_attempts = 6;
  /// @throws std::logic_error on a non-positive value.
  void validate() const;
};

/// Why following a path stopped (or why a grasp is infeasible at a pose).
enum class Stop {
  kEndOfPath,   ///< followed to the end
  kLimit,       ///< reached the requested maximum distance
  kNoIk,        ///< no IK solution at the next state
  kCollision,   ///< the robot collides at the next state (see `hit`)
  kIkJump,      ///< an IK solution exists at the next state, but not within the joint-step bound
  kOutOfReach,  ///< no IK solution, proven cheaply: the tool target is beyond the arm's reach
};
const char* toString(Stop s);

class GraspChecker {
 public:
  /// @param world  the scene (and a problem's obstacles); its movable body is the held object
  GraspChecker(std::shared_ptr<const robot::RobotModel> model, const Configuration& X_WR,
               const collision::CollisionWorld& world, GraspSet grasps, FeasibilityParams params = {});

  const robot::RobotModel& model() const { return *model_; }
  const GraspSet& grasps() const { return grasps_; }
  const FeasibilityParams& params() const { return params_; }
  const robot::RobotCollisionChecker& collision() const { return collision_; }
  const Configuration& robotPose() const { return X_WR_; }
  const Metric& metric() const { return metric_; }
  double resolution() const { return resolution_; }
  bool graspForArm(int arm, int grasp) const;
  /// The robot's joint vector with every arm at home (grippers closed).
  const Eigen::VectorXd& homeVariables() const { return home_; }
  /// Whether a tool target (arm base frame) is within the arm's reach bound
  /// (KinematicChain::reach): false proves there is no IK solution.
  bool withinReach(int arm, const Configuration& X_BT) const;
  /// The tool target of `grasp` with the object at X_WO, in the arm's base frame.
  Configuration toolTarget(int arm, int grasp, const Configuration& X_WO) const;

 private:
  std::shared_ptr<const robot::RobotModel> model_;
  Configuration X_WR_;
  robot::RobotCollisionChecker collision_;
  GraspSet grasps_;
  FeasibilityParams params_;
  Metric metric_;
  double resolution_;
  Eigen::VectorXd home_;
  std::vector<Configuration> X_BW_;  // per arm: world -> arm base
  std::vector<std::vector<char>> for_arm_;
};

/// The rest of the robot while one arm is checked: what the other arms do.
/// Default: every arm at home, grippers as in the model's default, nothing held
/// (what feasibility assumed before several arms were supported).
struct RobotContext {
  /// The full joint vector (RobotModel's variables): the other arms' joints and
  /// grippers. Empty: GraspChecker::homeVariables(). The checked arm's chain and
  /// gripper joints in it are overwritten.
  Eigen::VectorXd q;
  /// Other arms holding the object at their grasps (their touch links may touch
  /// it; the checked arm is added to the set while it holds). Must not contain
  /// the checked arm.
  robot::HoldingArms holding;
};

/// Per-thread scratch: the robot's joint vector and link poses.
struct GraspWorkspace {
  explicit GraspWorkspace(const GraspChecker& checker) : robot(checker.model()) {}
  robot::Workspace robot;
};

struct [[nodiscard]] PoseFeasibility {
  bool feasible = false;
  Stop reason = Stop::kNoIk;                      ///< kNoIk or kCollision when infeasible
  robot::ArmVector q = robot::ArmVector::Zero();  ///< the arm's joints when feasible
  robot::CollisionReport hit;                     ///< the last collision found, when kCollision
};

/// Is `grasp` feasible for `arm` with the object at X_WO and the rest of the robot
/// as in `context`? Every link is checked: against the scene and obstacles, the
/// other arms at their context joints, and the object (only the touch links of
/// `arm` and of the context's holding arms may touch it). With another arm holding
/// in the context this is the hand-off test: the incoming grasp is feasible while
/// the outgoing arm holds, and the arms do not collide.
PoseFeasibility checkAtPose(const GraspChecker& checker, GraspWorkspace& ws, int arm, int grasp,
                            const Configuration& X_WO, Rng& rng, const RobotContext& context = {});

/// The states followPath accepted, for a caller that replays them (plan
/// extraction): s[i] the path distance [metric units, from the path's start] and
/// q[i] the arm's joints there; the start state first, the last usable one last.
struct FollowedStates {
  std::vector<double> s;
  std::vector<robot::ArmVector> q;
};

struct [[nodiscard]] PathFeasibility {
  Stop stop = Stop::kNoIk;
  double distance = 0;                            ///< how far [metric units] from the start point the grasp was used
  int states = 0;                                 ///< states checked after the start
  robot::ArmVector q = robot::ArmVector::Zero();  ///< the arm at the last usable state
  robot::CollisionReport hit;                     ///< when kCollision
};

/// Follows the polyline `path` of object configurations from the point `start`
/// [metric units along the path] with the arm at q_start (feasible there, e.g. from
/// checkAtPose), stepping at most checker.resolution() with tracking IK and a
/// collision check at every state, up to `max_distance` from the start.
/// `rng` is used only to tell kNoIk from kIkJump (a cold solve) when tracking fails:
/// kIkJump when a solution exists but not within the joint-step bound of the last
/// one, kNoIk when there is none. The other arms stay at their `context` joints;
/// at every state the pairs that the moving arm can change are checked, and every
/// link against the object (the rest was checked at the start, by checkAtPose).
PathFeasibility followPath(const GraspChecker& checker, GraspWorkspace& ws, int arm, int grasp,
                           const std::vector<Configuration>& path, double start, const robot::ArmVector& q_start,
                           Rng& rng, double max_distance = std::numeric_limits<double>::infinity(),
                           const RobotContext& context = {}, FollowedStates* states = nullptr);

/// checkAtPose at the start point, then followPath from there; distance 0 and the
/// reason when the grasp is infeasible at the start.
PathFeasibility followPath(const GraspChecker& checker, GraspWorkspace& ws, int arm, int grasp,
                           const std::vector<Configuration>& path, double start, Rng& rng,
                           double max_distance = std::numeric_limits<double>::infinity(),
                           const RobotContext& context = {});

// ---- straight tool lines: approach and retreat ---------------------------------------

/// Which straight line of a grasp (moveit_msgs/Grasp, grasp_set.hpp).
enum class ToolLine {
  /// pre_grasp_approach: the tool moves along its direction from the pre-grasp pose
  /// (the grasp pose moved back by desired_distance against the direction) to the grasp.
  kApproach,
  /// post_grasp_retreat: the tool moves from the grasp out along its direction by
  /// desired_distance.
  kRetreat,
};
const char* toString(ToolLine l);

enum class LineStatus {
  kOk,         ///< the whole desired_distance is free
  kNoIk,       ///< no IK solution at the next state
  kIkJump,     ///< a solution exists there, but not within the joint-step bound
  kCollision,  ///< the robot collides at the next state (see `hit`)
};
const char* toString(LineStatus s);

struct [[nodiscard]] ToolLineResult {
  LineStatus status = LineStatus::kOk;
  /// The arm's joints at each checked state, in the order of the motion: for the
  /// approach from the furthest free state to the grasp, for the retreat from the
  /// grasp outwards. The first (approach: last) one is q at the grasp.
  std::vector<robot::ArmVector> waypoints;
  /// How far the line is free, from the grasp outwards [m]: desired_distance when
  /// kOk, else the last free state's distance. Compare it to min_distance for a
  /// shorter but still acceptable line (moveit_msgs/GripperTranslation).
  double distance = 0;
  double desired_distance = 0, min_distance = 0;  ///< [m], from the grasp
  robot::CollisionReport hit;                     ///< when kCollision
  bool ok() const { return status == LineStatus::kOk; }
  /// Free for at least min_distance (the line may then be shortened to `distance`).
  bool acceptable() const { return ok() || distance >= min_distance; }
};

/// Checks the straight tool line of `grasp` for `arm`, with the object at X_WO and
/// the arm at q_grasp on the grasp (e.g. from checkAtPose). The line is walked from
/// the grasp outwards (where the joints are known) in steps of at most the scene's
/// resolution [m of tool travel], with tracking IK seeded by the previous state (a
/// jump or a missing solution ends it, told apart by a cold solve from `rng`). The
/// gripper is at its pre-grasp opening all along (approaching open, and opened to
/// release before retreating). Each state is checked against the scene and
/// obstacles, the other arms at their `context` joints, and the object: at the
/// grasp itself the arm's touch links may touch it, elsewhere along the line no
/// link of the arm may (an open gripper off its grasp touches nothing); the
/// context's holding arms keep their touch contact throughout (a hand-off: the
/// other arm holds while this one approaches or retreats).
/// A desired_distance of 0 gives kOk with the grasp state alone.
ToolLineResult followToolLine(const GraspChecker& checker, GraspWorkspace& ws, int arm, int grasp,
                              const Configuration& X_WO, const robot::ArmVector& q_grasp, ToolLine line, Rng& rng,
                              const RobotContext& context = {});

}  // namespace regrip::grasps
