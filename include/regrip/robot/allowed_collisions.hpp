#pragma once
// The allowed-collision list derived as MoveIt's setup assistant derives it
// (moveit_setup_assistant, compute_default_collisions; docs/robot.md, "Allowed
// collisions"): link pairs that need no self-collision check, each with MoveIt's
// reason. `regrip robot setup` writes the result as an SRDF; RobotModel::load
// derives the cheap part of it when no SRDF is given.
#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "regrip/robot/model.hpp"
#include "regrip/robot/srdf.hpp"

namespace regrip::robot {

/// MoveIt's default configuration: each variable at 0 when within its limits, else
/// mid-range (moveit::core::JointModel default positions). Not the arms' home.
Eigen::VectorXd moveitDefaultVariables(const RobotModel& model);

/// The derived allowed collisions of `model` (its own list is not consulted), in
/// MoveIt's order and with its reasons: "Adjacent" (links joined by one joint, or by
/// a chain of joints through links without collision geometry, or rigidly joined
/// through fixed joints only), "Default", "Always", "Never". Each pair once, a < b.
/// Cost: (always_samples + never_samples + 1) forward kinematics and narrow-phase
/// checks of every remaining pair.
std::vector<AllowedCollision> deriveAllowedCollisions(const RobotModel& model, const AclParams& params);

/// Every link pair of model.selfCollisionPairs() that collides under joint vector
/// q (the robot's root at the identity), in pair order.
std::vector<std::pair<int, int>> selfCollisionsAt(const RobotModel& model, const Eigen::VectorXd& q);

/// What `regrip robot setup` writes: an SRDF of `model` for the user to keep and
/// pass back (robot.yaml `srdf:`).
struct RobotSetup {
  /// One chain group per arm (base link to tool frame), its end effector (the
  /// links below the arm's last joint off the chain, as group "<arm>_hand"), the
  /// arm's home as group_state "home", and disable_collisions: deriveAllowedCollisions
  /// plus the model's own pairs whose reason is not a derived one (the groups file's,
  /// an SRDF's "User" pairs), reasons kept.
  Srdf srdf;
  /// Pairs still colliding at the model's home under that list (loading the SRDF
  /// would refuse them).
  std::vector<std::pair<int, int>> home_collisions;
};
RobotSetup setupSrdf(const RobotModel& model, const AclParams& params);

}  // namespace regrip::robot
