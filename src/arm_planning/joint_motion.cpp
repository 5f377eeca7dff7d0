#include "regrip/arm_planning/joint_motion.hpp"

#include <algorithm>
#include <cmath>

#include "regrip/core/error.hpp"

namespace regrip::arm_planning {

int jointSteps(const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b, double max_step) {
  REGRIP_CHECK(q_a.size() == q_b.size(), "joint vectors of different sizes");
  REGRIP_CHECK(max_step > 0 && std::isfinite(max_step), "the step bound must be positive");
  const double largest = q_a.size() == 0 ? 0.0 : (q_b - q_a).cwiseAbs().maxCoeff();
  REGRIP_CHECK(std::isfinite(largest), "non-finite joint vector");
  return std::max(1, int(std::ceil(largest / max_step)));
}

Eigen::VectorXd interpolateJoints(const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b, double t) {
  if (t >= 1.0) return q_b;  // exactly the endpoint, not q_a + (q_b - q_a) rounded
  if (t <= 0.0) return q_a;
  return q_a + t * (q_b - q_a);
}

JointMotionCheck checkJointMotion(const robot::RobotModel& model, int arm, const Eigen::VectorXd& q_a,
                                  const Eigen::VectorXd& q_b, const RobotStateValidity& validity, double resolution) {
  REGRIP_CHECK(arm >= 0 && arm < int(model.arms().size()), "no such arm");
  REGRIP_CHECK(q_a.size() == model.variableCount() && q_b.size() == model.variableCount(),
               "full joint vectors expected");
  // One arm's motion: every joint outside its chain stays put (a gripper or the
  // other arm moving here would go unnoticed by the caller's bookkeeping).
  Eigen::VectorXd others = q_b - q_a;
  for (int v : model.arm(arm).variables) others[v] = 0;
  REGRIP_CHECK(others.isZero(0.0), "joints outside the arm differ between q_a and q_b");

  JointMotionCheck result;
  result.steps = jointSteps(q_a, q_b, resolution);
  result.last_valid = 0.0;
  for (int i = 1; i <= result.steps; ++i) {
    const double t = double(i) / result.steps;
    ++result.checks;
    if (!validity(interpolateJoints(q_a, q_b, t))) {
      result.first_invalid = t;
      return result;
    }
    result.last_valid = t;
  }
  return result;
}

std::vector<Eigen::VectorXd> densifyJointPath(const std::vector<Eigen::VectorXd>& waypoints, double max_step) {
  REGRIP_CHECK(max_step > 0 && std::isfinite(max_step), "the step bound must be positive");
  if (waypoints.size() < 2) return waypoints;
  std::vector<Eigen::VectorXd> out{waypoints.front()};
  for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
    const Eigen::VectorXd& a = waypoints[k];
    const Eigen::VectorXd& b = waypoints[k + 1];
    const int n = jointSteps(a, b, max_step);
    for (int i = 1; i <= n; ++i) out.push_back(interpolateJoints(a, b, double(i) / n));
  }
  return out;
}

}  // namespace regrip::arm_planning
