#pragma once
// Grasp feasibility (paper section III-B): a grasp g is feasible for an arm at an
// object pose when the arm has an IK solution for the tool pose X_WO * X_OT(g) and
// the robot then collides with nothing (fixed object, obstacles, itself and the
// other arm, the object except at the grasp's touch links); it is feasible along a
// trajectory when, moreover, the IK solution does not jump. followPath walks an
// object path at the scene's motion-check resolution with tracking IK and says how
// far the grasp can be used and why it stopped.
//
// A GraspChecker is immutable and shared by all threads; each thread has its own
// GraspWorkspace (STYLE.md 4).
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "regrip/collision/world.hpp"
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
  kEndOfPath,  ///< followed to the end
  kLimit,      ///< reached the requested maximum distance
  kNoIk,       ///< no IK solution at the next state
  kCollision,  ///< the robot collides at the next state (see `hit`)
  kIkJump,     ///< an IK solution exists at the next state, but not within the joint-step bound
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

/// Per-thread scratch: the robot's joint vector (other arms at home) and link poses.
struct GraspWorkspace {
  explicit GraspWorkspace(const GraspChecker& checker) : robot(checker.model()) {}
  robot::Workspace robot;
};

struct [[nodiscard]] PoseFeasibility {
  bool feasible = false;
  Stop reason = Stop::kNoIk;  ///< kNoIk or kCollision when infeasible
  robot::ArmVector q = robot::ArmVector::Zero();  ///< the arm's joints when feasible
  robot::CollisionReport hit;                     ///< the last collision found, when kCollision
};

/// Is `grasp` feasible for `arm` with the object at X_WO (other arms at home)?
PoseFeasibility checkAtPose(const GraspChecker& checker, GraspWorkspace& ws, int arm, int grasp,
                            const Configuration& X_WO, Rng& rng);

struct [[nodiscard]] PathFeasibility {
  Stop stop = Stop::kNoIk;
  double distance = 0;  ///< how far [metric units] from the start point the grasp was used
  int states = 0;       ///< states checked after the start
  robot::ArmVector q = robot::ArmVector::Zero();  ///< the arm at the last usable state
  robot::CollisionReport hit;                     ///< when kCollision
};

/// Follows the polyline `path` of object configurations from the point `start`
/// [metric units along the path] with the arm at q_start (feasible there, e.g. from
/// checkAtPose), stepping at most checker.resolution() with tracking IK and a
/// collision check at every state, up to `max_distance` from the start.
/// `rng` is used only to tell kNoIk from kIkJump (a cold solve) when tracking fails.
PathFeasibility followPath(const GraspChecker& checker, GraspWorkspace& ws, int arm, int grasp,
                           const std::vector<Configuration>& path, double start, const robot::ArmVector& q_start,
                           Rng& rng, double max_distance = std::numeric_limits<double>::infinity());

/// checkAtPose at the start point, then followPath from there; distance 0 and the
/// reason when the grasp is infeasible at the start.
PathFeasibility followPath(const GraspChecker& checker, GraspWorkspace& ws, int arm, int grasp,
                           const std::vector<Configuration>& path, double start, Rng& rng,
                           double max_distance = std::numeric_limits<double>::infinity());

/// The configuration `s` [metric units] along the polyline (clamped to its ends).
Configuration pointAlong(const Metric& metric, const std::vector<Configuration>& path, double s);
double pathLength(const Metric& metric, const std::vector<Configuration>& path);

}  // namespace regrip::grasps
