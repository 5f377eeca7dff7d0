#pragma once
// Straight motions in joint space (docs/arm_planning.md): the segment check that
// the arm planner's motion validator uses, and the densification that the plan and
// its validator use, both with one meaning of "resolution": the largest step any
// single joint makes between two consecutive states [rad for revolute joints, m for
// prismatic ones] — a max-norm bound per joint, not a Euclidean one.
//
// Collision is not this layer's business: the caller supplies a validity callback
// over the full robot joint vector (RobotModel's variables) and checks there
// whatever applies (scene, obstacles, the other arm, the held object).
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "regrip/robot/model.hpp"

namespace regrip::arm_planning {

/// True when the robot at the full joint vector `q_robot` is valid (collision-free
/// and whatever else the caller requires). Called only from the thread that called
/// checkJointMotion / planArmMotion, never concurrently by this layer; it may keep
/// per-thread scratch (a robot::Workspace) in its captures.
using RobotStateValidity = std::function<bool(const Eigen::VectorXd& q_robot)>;

struct JointMotionCheck;

/// A certified check of the straight joint motion q_a -> q_b from a valid state q_a
/// (robot::RobotCollisionChecker::certifyMotion; docs/collision.md): valid only when
/// the motion is free at every instant, not only at sampled states. `checks` counts
/// the states it visited, first_invalid the fraction where it failed; last_valid is
/// 0 on failure (no prefix is claimed).
using RobotMotionCheck = std::function<JointMotionCheck(const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b)>;

/// Number of equal steps that take `q_a` to `q_b` with no coordinate moving more
/// than `max_step`: ceil(max_i |q_b[i] - q_a[i]| / max_step), at least 1.
/// @throws std::logic_error when the sizes differ or max_step is not positive.
int jointSteps(const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b, double max_step);

/// The point at fraction `t` of the straight segment; exactly `q_b` at t = 1 and
/// exactly `q_a` at t = 0.
Eigen::VectorXd interpolateJoints(const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b, double t);

struct [[nodiscard]] JointMotionCheck {
  /// Fraction t in (0, 1] of the first invalid state along the segment; empty when
  /// every checked state is valid.
  std::optional<double> first_invalid;
  /// Fraction of the last checked state before the first invalid one (0 = q_a);
  /// 1 when the motion is valid.
  double last_valid = 1.0;
  int steps = 0;   ///< n: states checked at t = i / n
  int checks = 0;  ///< validity calls made (n when valid; fewer when it stops early)
  bool valid() const { return !first_invalid.has_value(); }
};

/// Checks the straight joint-space motion of one arm from `q_a` to `q_b` (full
/// joint vectors that differ only in the arm's chain joints): the states at
/// t = i / n for i = 1..n, n = jointSteps(q_a, q_b, resolution), in order, stopping
/// at the first invalid one. `q_a` itself is not checked (OMPL's convention for
/// motions: the caller has checked the state it moves from); `q_b` is.
/// No joint moves more than `resolution` between consecutive checked states.
/// @throws std::logic_error on vectors of the wrong size, joints outside the arm
///         that differ, a bad arm index or a non-positive resolution.
JointMotionCheck checkJointMotion(const robot::RobotModel& model, int arm, const Eigen::VectorXd& q_a,
                                  const Eigen::VectorXd& q_b, const RobotStateValidity& validity, double resolution);

/// The waypoints with points inserted on every straight segment so that no
/// coordinate moves more than `max_step` between consecutive points: segment k is
/// split into jointSteps(w_k, w_k+1, max_step) equal steps. Every input waypoint
/// is kept exactly, in order; all coordinates are interpolated (any number of arms
/// may move). Fewer than two waypoints are returned unchanged.
/// @throws std::logic_error when the sizes differ or max_step is not positive.
std::vector<Eigen::VectorXd> densifyJointPath(const std::vector<Eigen::VectorXd>& waypoints, double max_step);

}  // namespace regrip::arm_planning
