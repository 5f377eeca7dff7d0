#include "regrip/scene/perturb.hpp"

#include <cmath>
#include <numbers>

#include "regrip/core/error.hpp"

namespace regrip::scene {

namespace {

void finiteNonNegative(double v, const char* field) {
  if (!std::isfinite(v)) throw InputError("", field, "must be a finite number");
  if (v < 0) throw InputError("", field, "must not be negative");
}

}  // namespace

void PerturbParams::validate() const {
  if (offset_m) finiteNonNegative(*offset_m, "offset_m");
  finiteNonNegative(turn_rad, "turn_rad");
  if (turn_rad > std::numbers::pi) throw InputError("", "turn_rad", "must be at most pi");
  finiteNonNegative(tilt_rad, "tilt_rad");
  if (tilt_rad > std::numbers::pi / 2) throw InputError("", "tilt_rad", "must be at most pi/2");
  if (!body_axis.allFinite()) throw InputError("", "body_axis", "must be finite");
  if (body_axis.norm() < 1e-9) throw InputError("", "body_axis", "must not be zero");
  if (max_draws_per_accept < 1) throw InputError("", "max_draws_per_accept", "must be at least 1");
}

PerturbParams PerturbParams::resolved(double metric_length) const {
  PerturbParams p = *this;
  if (!p.offset_m) p.offset_m = 0.005 * lengthScale(metric_length);  // 0.1 L
  return p;
}

const char* toString(PerturbStatus s) {
  switch (s) {
    case PerturbStatus::kComplete:
      return "complete";
    case PerturbStatus::kDrawLimit:
      return "draw_limit";
  }
  return "?";
}

Configuration drawPerturbation(const Configuration& X, const PerturbParams& params, Rng& rng) {
  // Uniform in the ball: a uniform direction, and a radius whose cube is uniform
  // (the volume within radius r grows as r^3).
  const Eigen::Vector3d dir = rng.unitVector();
  REGRIP_CHECK(params.offset_m.has_value(), "offset_m must be set (PerturbParams::resolved)");
  const double r = *params.offset_m * std::cbrt(rng.uniform01());
  const Eigen::Vector3d a = params.body_axis.normalized();
  const double turn = rng.uniform(-params.turn_rad, params.turn_rad);
  // The tilt axis: uniform on the circle of unit vectors perpendicular to a.
  const Eigen::Vector3d e1 = a.unitOrthogonal(), e2 = a.cross(e1);
  const double psi = rng.uniform(0.0, 2.0 * std::numbers::pi);
  const double tilt = rng.uniform(0.0, params.tilt_rad);
  const Eigen::Quaterniond R_turn(Eigen::AngleAxisd(turn, a));
  const Eigen::Quaterniond R_tilt(Eigen::AngleAxisd(tilt, std::cos(psi) * e1 + std::sin(psi) * e2));
  return {X.p + r * dir, (X.q * R_tilt * R_turn).normalized()};
}

PerturbResult perturbWithinCage(const collision::CollisionWorld& world, const Configuration& X, int count,
                                const PerturbParams& params, Rng& rng) {
  params.validate();
  REGRIP_CHECK(count >= 0, "count must not be negative");
  REGRIP_CHECK(world.isValid(X), "the configuration to perturb must be valid in the world");
  const PerturbParams p = params.resolved(world.metric().L());
  PerturbResult out;
  const long long limit = static_cast<long long>(count) * p.max_draws_per_accept;
  while (int(out.configurations.size()) < count) {
    if (out.draws >= limit) {
      out.status = PerturbStatus::kDrawLimit;
      break;
    }
    ++out.draws;
    const Configuration Y = drawPerturbation(X, p, rng);
    if (!world.isValid(Y)) {
      ++out.rejected_invalid;
    } else if (!world.isMotionValid(X, Y)) {
      ++out.rejected_motion;  // perhaps free, but not shown to be in X's cage
    } else {
      out.configurations.push_back(Y);
    }
  }
  return out;
}

PerturbedProblems perturbProblem(const Puzzle& puzzle, const Problem& problem, int count, const PerturbParams& params,
                                 std::uint64_t seed) {
  params.validate();
  validateProblem(puzzle, problem);
  const collision::CollisionWorld world = puzzle.worldFor(problem);
  Rng rng(seed);
  PerturbedProblems out;
  out.start = perturbWithinCage(world, problem.start, count, params, rng);
  out.goal = perturbWithinCage(world, problem.goal, count, params, rng);
  const std::size_t n = std::min(out.start.configurations.size(), out.goal.configurations.size());
  for (std::size_t i = 0; i < n; ++i) {
    Problem p = problem;
    p.name = problem.name + "#" + std::to_string(i);
    p.start = out.start.configurations[i];
    p.goal = out.goal.configurations[i];
    out.problems.push_back(std::move(p));
  }
  if (out.start.status != PerturbStatus::kComplete || out.goal.status != PerturbStatus::kComplete)
    out.status = PerturbStatus::kDrawLimit;
  out.start.configurations.clear();
  out.goal.configurations.clear();
  return out;
}

}  // namespace regrip::scene
