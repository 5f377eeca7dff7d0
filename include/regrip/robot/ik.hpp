#pragma once
// Inverse kinematics, our own (KDL's LMA breaks next to OMPL,
// and is slow): Levenberg-Marquardt on the 6x7 geometric Jacobian with adaptive
// damping, every step clamped into the joint limits, random restarts from a seeded
// Rng, an iteration and an attempt budget (deterministic: the same seed gives the
// same answer on a fast or a slow machine), and a wall-time guard against runaway
// work that reports when it fired. And a tracking mode for following a path of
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
  /// The seed plus random restarts (cold solves only): what ends a failing cold
  /// solve. 110 is what the former 5 ms CPU-time budget allowed on the reference
  /// machine (109 to 113 restarts per failing solve, docs/robot.md "Kinematics and
  /// IK"), so a failing solve costs what it did, but the count no longer depends
  /// on the machine's speed or load.
  int max_attempts = 110;
  /// Wall time [s] after which a cold solve stops between attempts even though
  /// attempts remain, with IkResult::guard_fired set. Only a guard against runaway
  /// work (a budget of millions of attempts, a stalled machine): at the defaults a
  /// failing solve takes about 5 ms, 50 times less, so the guard never decides a
  /// result and results stay deterministic.
  double wall_guard_s = 0.25;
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
  /// The wall-time guard ended the solve before max_attempts: the answer then
  /// depends on the machine's speed (a caller may report or retry it).
  bool guard_fired = false;
  bool solved() const { return status == IkStatus::kSolved; }
};

/// Cold solve for the tool pose X_BT (tool in the chain's base frame): the first
/// attempt starts from `seed` (clamped into the limits), later ones from uniform
/// random joint vectors drawn from `rng`, up to params.max_attempts (or until the
/// wall-time guard fires, see IkParams::wall_guard_s). Continuous joints of the result are
/// wrapped into [-pi, pi).
IkResult solveIk(const KinematicChain& chain, const Configuration& X_BT, const ArmVector& seed, Rng& rng,
                 const IkParams& params = {});

/// Tracking solve: one LM attempt from `previous` (no restarts, no wrapping), then
/// the jump test against `previous`.
IkResult trackIk(const KinematicChain& chain, const Configuration& X_BT, const ArmVector& previous,
                 const IkParams& params = {});

}  // namespace regrip::robot
