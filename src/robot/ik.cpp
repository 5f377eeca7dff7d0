#include "regrip/robot/ik.hpp"

#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>

#include "regrip/core/error.hpp"

namespace regrip::robot {

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix7 = Eigen::Matrix<double, kMaxArmDof, kMaxArmDof>;

struct Target {
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
};

struct Iterate {
  ArmVector q;
  ArmJacobian J;
  Vector6 e;  ///< [position error; rotation vector], target minus current
  double cost;
};

inline void evaluate(const KinematicChain& chain, const Target& t, Iterate& it) {
  const Frame X = chain.forward(it.q, it.J);
  it.e.head<3>() = t.p - X.p;
  it.e.tail<3>() = rotationError(t.R, X.R);
  it.cost = it.e.squaredNorm();
}

inline bool converged(const Iterate& it, const IkParams& P) {
  return it.e.head<3>().squaredNorm() <= P.position_tolerance * P.position_tolerance &&
         it.e.tail<3>().squaredNorm() <= P.orientation_tolerance * P.orientation_tolerance;
}

// One Levenberg-Marquardt descent from it.q. Minimises |e|^2 (metres and radians
// weighted alike: the PR2 arm is about a metre long, so a radian at the tool and a
// metre are of one order). Each step solves (J^T J + lambda I) dq = J^T e, is
// clamped into the limits, and is accepted only when it lowers the cost; lambda
// shrinks after an accepted step (towards Gauss-Newton, fast final convergence) and
// grows after a rejected one (towards a short gradient step). The attempt ends at
// tolerance, at the iteration budget, or when lambda explodes (stuck against a
// limit or in a local minimum), leaving the restart to the caller.
bool descend(const KinematicChain& chain, const Target& t, const IkParams& P, Iterate& it, int& iterations) {
  evaluate(chain, t, it);
  double lambda = P.initial_damping;
  Iterate trial;
  for (int k = 0; k < P.max_iterations; ++k) {
    if (converged(it, P)) return true;
    ++iterations;
    const Matrix7 H = it.J.transpose() * it.J;
    const ArmVector g = it.J.transpose() * it.e;
    bool accepted = false;
    while (!accepted) {
      Matrix7 A = H;
      A.diagonal().array() += lambda;
      ArmVector dq = A.llt().solve(g);
      // Joints resting on a limit that the step pushes further out are frozen and
      // the step re-solved for the others (an active-set projection): clamping
      // alone would waste the step on a joint that cannot move.
      std::uint32_t frozen = 0;
      for (int i = 0; i < chain.dof(); ++i)
        if ((it.q[i] <= chain.lower()[i] && dq[i] < 0) || (it.q[i] >= chain.upper()[i] && dq[i] > 0)) frozen |= 1u << i;
      if (frozen) {
        Matrix7 Af = A;
        ArmVector gf = g;
        for (int i = 0; i < chain.dof(); ++i)
          if (frozen & (1u << i)) {
            Af.row(i).setZero();
            Af.col(i).setZero();
            Af(i, i) = 1.0;
            gf[i] = 0.0;
          }
        dq = Af.llt().solve(gf);
      }
      trial.q = chain.clamp(it.q + dq);
      evaluate(chain, t, trial);
      if (trial.cost < it.cost) {
        it = trial;
        lambda = std::max(lambda * 0.2, 1e-9);
        accepted = true;
      } else {
        lambda *= 8.0;
        if (lambda > 1e3) return converged(it, P);
      }
    }
  }
  return converged(it, P);
}

inline Target targetOf(const Configuration& X) { return {X.q.normalized().toRotationMatrix(), X.p}; }

IkResult finish(const Iterate& it, IkStatus status, int iterations, int attempts) {
  IkResult r;
  r.status = status;
  r.q = it.q;
  r.position_error = it.e.head<3>().norm();
  r.orientation_error = it.e.tail<3>().norm();
  r.iterations = iterations;
  r.attempts = attempts;
  return r;
}

}  // namespace

void IkParams::validate() const {
  REGRIP_CHECK(position_tolerance > 0 && orientation_tolerance > 0, "IK tolerances must be positive");
  REGRIP_CHECK(max_iterations > 0 && max_attempts > 0, "IK iteration and attempt budgets must be positive");
  REGRIP_CHECK(wall_guard_s > 0, "IK wall-time guard must be positive");
  REGRIP_CHECK(max_joint_step > 0, "IK joint-step bound must be positive");
  REGRIP_CHECK(initial_damping > 0, "IK damping must be positive");
}

const char* toString(IkStatus s) {
  switch (s) {
    case IkStatus::kSolved:
      return "solved";
    case IkStatus::kNoSolution:
      return "no IK solution";
    case IkStatus::kJump:
      return "IK jump";
  }
  return "?";
}

IkResult solveIk(const KinematicChain& chain, const Configuration& X_BT, const ArmVector& seed, Rng& rng,
                 const IkParams& P) {
  const Target t = targetOf(X_BT);
  // The attempt count ends the solve; the wall clock only guards against runaway
  // work (IkParams::wall_guard_s), so the answer does not depend on the machine.
  using Clock = std::chrono::steady_clock;
  const Clock::time_point guard =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(P.wall_guard_s));
  Iterate it, best;
  best.cost = std::numeric_limits<double>::infinity();
  int iterations = 0;
  for (int attempt = 1; attempt <= P.max_attempts; ++attempt) {
    it.q = attempt == 1 ? chain.clamp(seed) : chain.random(rng);
    if (descend(chain, t, P, it, iterations)) {
      for (int i = 0; i < chain.dof(); ++i)
        if (chain.joint(i).continuous) it.q[i] = std::remainder(it.q[i], 2 * M_PI);
      return finish(it, IkStatus::kSolved, iterations, attempt);
    }
    if (it.cost < best.cost) best = it;
    if (attempt < P.max_attempts && Clock::now() > guard) {
      IkResult r = finish(best, IkStatus::kNoSolution, iterations, attempt);
      r.guard_fired = true;
      return r;
    }
  }
  return finish(best, IkStatus::kNoSolution, iterations, P.max_attempts);
}

IkResult trackIk(const KinematicChain& chain, const Configuration& X_BT, const ArmVector& previous, const IkParams& P) {
  const Target t = targetOf(X_BT);
  Iterate it;
  it.q = chain.clamp(previous);
  int iterations = 0;
  if (!descend(chain, t, P, it, iterations)) return finish(it, IkStatus::kNoSolution, iterations, 1);
  const double step = (it.q - previous).head(chain.dof()).cwiseAbs().maxCoeff();
  return finish(it, step > P.max_joint_step ? IkStatus::kJump : IkStatus::kSolved, iterations, 1);
}

}  // namespace regrip::robot
