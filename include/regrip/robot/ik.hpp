#pragma once
// Inverse kinematics, our own (shared/DESIGN.md: KDL's LMA breaks next to OMPL,
// and is slow): Levenberg-Marquardt on the 6x7 geometric Jacobian with adaptive
// damping, every step clamped into the joint limits, random restarts from a seeded
// Rng, an iteration and a time budget. And a tracking mode for following a path of
// tool poses (paper section III-B: "along a trajectory the IK solutions should not
// jump discontinuously"), seeded by the previous solution, that reports a jump when
// any joint would move more than a bound.
//
// No workspace: every intermediate is a fixed-size Eigen value on the stack, so the
// functions are thread-safe as long as each thread uses its own Rng.
#include "regrip/core/configuration.hpp"
#include "regrip/core/rng.hpp"
#include "regrip/robot/kinematics.hpp"

namespace regrip::robot {

struct IkParams {
  double position_tolerance = 1e-5;     ///< [m], tool origin
  double orientation_tolerance = 1e-4;  ///< [rad], tool orientation
  int max_iterations = 40;              ///< LM iterations per attempt (the seed, then each restart)
  int max_attempts = 200;               ///< the seed plus random restarts (cold solves only)
  double time_budget_s = 0.005;         ///< CPU time of the calling thread per cold solve; checked between attempts
  /// Tracking: a solution that moves any joint more than this from the previous
  /// solution is a jump [rad for revolute, m for prismatic joints].
  double max_joint_step = 0.3;
  double initial_damping = 1e-3;  ///< LM damping lambda at the start of an attempt (J^T J has units m^2)

  /// @throws std::logic_error on a non-positive tolerance, budget or bound.
  void validate() const;
};

enum class IkStatus {
  kSolved,      ///< within both tolerances and the joint limits
  kNoSolution,  ///< budget spent (cold) or LM from the previous solution did not converge (tracking)
  kJump,        ///< tracking: converged, but some joint moved more than max_joint_step
};

const char* toString(IkStatus s);

struct [[nodiscard]] IkResult {
  IkStatus status = IkStatus::kNoSolution;
  ArmVector q = ArmVector::Zero();  ///< the solution (or the best attempt's last iterate)
  double position_error = 0;        ///< [m]
  double orientation_error = 0;     ///< [rad]
  int iterations = 0;               ///< LM iterations, all attempts
  int attempts = 0;
  bool solved() const { return status == IkStatus::kSolved; }
};

/// Cold solve for the tool pose X_BT (tool in the chain's base frame): the first
/// attempt starts from `seed` (clamped into the limits), later ones from uniform
/// random joint vectors drawn from `rng`. Continuous joints of the result are
/// wrapped into [-pi, pi).
IkResult solveIk(const KinematicChain& chain, const Configuration& X_BT, const ArmVector& seed, Rng& rng,
                 const IkParams& params = {});

/// Tracking solve: one LM attempt from `previous` (no restarts, no wrapping), then
/// the jump test against `previous`.
IkResult trackIk(const KinematicChain& chain, const Configuration& X_BT, const ArmVector& previous,
                 const IkParams& params = {});

}  // namespace regrip::robot
