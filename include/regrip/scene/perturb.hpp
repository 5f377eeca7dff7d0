#pragma once
// Perturbed copies of a configuration that stay in its cage: starts and goals that
// are not exactly the ends of the operator's keyframe chains, so an object-level
// benchmark measures planning rather than the retrieval of the operator's answer
// (docs/benchmarks.md §2, "Perturbed queries").
//
// A draw moves the object's origin by an offset uniform in a ball of radius
// `offset_m` (world frame), turns it about a body axis (the ring's axis is its
// local z) by an angle uniform in [-turn_rad, +turn_rad], and optionally tilts
// that axis by up to `tilt_rad`. A draw X' of X is accepted when
//   (1) X' is valid in the world (free of every fixed body, inside the workspace), and
//   (2) the straight motion X -> X' (core/interpolation.hpp) is valid at the
//       world's resolution (collision::CollisionWorld::isMotionValid).
// "Still in the same cage" means: X' lies in the same connected component of free
// space as X. (2) is sufficient for that: it exhibits a free motion from X to X',
// checked to the same standard as every roadmap edge -- no point of the object
// moves more than the resolution between two checked states (core/metric.hpp),
// and the scene's resolution is a fraction of the narrowest clearance
// (docs/formats.md, "Scene"), so no step can jump through a wall. Every way out of
// the cage from X' is then a way out from X prefixed by that motion, and the
// reverse: a hooked ring stays hooked the same way, and the puzzle is as hard. (2)
// is not necessary -- X' may share X's component while its straight line to X is
// blocked -- so the test is conservative: such draws are rejected and counted
// (`rejected_motion`), never accepted in another cage.
#include <cstdint>
#include <optional>
#include <vector>

#include "regrip/collision/world.hpp"
#include "regrip/core/configuration.hpp"
#include "regrip/core/rng.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::scene {

struct PerturbParams {
  /// Radius of the ball the position offset is uniform in [m], in the world frame
  /// (the fixed object's). Unset: 0.1 L, L the scene's metric length (5 mm on the
  /// ring-and-card puzzle, whose gaps leave 1.5-2 mm a side across the card, 8 mm
  /// in a hole); resolved(L) fills it in.
  std::optional<double> offset_m;
  /// The turn about `body_axis` is uniform in [-turn_rad, +turn_rad] [rad], at most
  /// pi. 0.35 rad (20 deg) slides a hooked ring a fifth of its radius through its
  /// hole.
  double turn_rad = 0.35;
  /// After the turn, a tilt of the body axis about a uniformly random axis
  /// perpendicular to it, by an angle uniform in [0, tilt_rad] [rad], at most pi/2.
  /// 0: no tilt (the relative rotation is then about `body_axis` exactly).
  double tilt_rad = 0.0;
  /// The axis of the turn, in the moving object's own frame (normalized when
  /// used; must not be zero). The ring's axis is its local z (docs/puzzle.md).
  Eigen::Vector3d body_axis = Eigen::Vector3d::UnitZ();
  /// Draws allowed per configuration asked for before giving up (kDrawLimit).
  int max_draws_per_accept = 1000;

  /// @throws InputError naming the field ("offset_m", "turn_rad", "tilt_rad",
  /// "body_axis", "max_draws_per_accept") for a NaN, negative or out-of-range value.
  void validate() const;
  /// A copy with offset_m filled in for metric length `metric_length` when unset.
  PerturbParams resolved(double metric_length) const;
};

enum class PerturbStatus {
  kComplete,   ///< as many configurations as asked for
  kDrawLimit,  ///< count * max_draws_per_accept draws made, fewer accepted
};
const char* toString(PerturbStatus s);  ///< "complete", "draw_limit"

struct PerturbResult {
  PerturbStatus status = PerturbStatus::kComplete;
  std::vector<Configuration> configurations;  ///< the accepted draws, in draw order
  int draws = 0;                              ///< every draw made, accepted or not
  int rejected_invalid = 0;                   ///< the drawn state itself invalid (collision, bounds)
  int rejected_motion = 0;                    ///< valid, but the straight motion from the original is not
  int rejected() const { return rejected_invalid + rejected_motion; }
};

/// One draw without any check: X moved by the offset, turned and tilted as
/// `params` says (q' = q * R_tilt * R_turn, both in the body frame). Consumes the
/// same number of variates every call.
/// @pre params.validate() passes and params.offset_m is set (resolved).
Configuration drawPerturbation(const Configuration& X, const PerturbParams& params, Rng& rng);

/// `count` draws of X accepted by the cage test above (states and motions of
/// `world`, at its resolution), drawn with `rng`: same generator state, same
/// result. Cost: per draw one state check and, for a valid one, one motion check.
/// @throws InputError from params.validate().
/// @throws std::logic_error when X is invalid in `world` or count < 0.
[[nodiscard]] PerturbResult perturbWithinCage(const collision::CollisionWorld& world, const Configuration& X, int count,
                                              const PerturbParams& params, Rng& rng);

struct PerturbedProblems {
  PerturbStatus status = PerturbStatus::kComplete;  ///< kDrawLimit when start or goal ran out
  /// Copies of the problem (obstacles included) named "<name>#<i>", i = 0..count-1,
  /// with perturbed start and goal; fewer than count on kDrawLimit.
  std::vector<Problem> problems;
  PerturbResult start, goal;  ///< the draws' counts (their configurations are in `problems`)
};

/// `count` perturbed copies of `problem`, start and goal each perturbed within its
/// cage in the problem's world (Puzzle::worldFor: the fixed object and the
/// problem's obstacles). Starts are drawn first, then goals, from Rng(seed): the
/// same seed gives the same queries, and problems with the same start and goal
/// (change, change_obstacle) draw the same candidates.
/// @throws InputError from params.validate() or scene::validateProblem.
[[nodiscard]] PerturbedProblems perturbProblem(const Puzzle& puzzle, const Problem& problem, int count,
                                               const PerturbParams& params, std::uint64_t seed);

}  // namespace regrip::scene
