#include "regrip/robot/motion_bounds.hpp"

#include <algorithm>
#include <cmath>

#include "regrip/core/error.hpp"

namespace regrip::robot {

namespace {

// The largest |value| a prismatic joint takes: its own limits, or for a mimic joint
// the leader's limits mapped through multiplier and offset.
double stroke(const RobotModel& model, const Joint& J) {
  if (J.variable >= 0) return std::max(std::abs(J.lower), std::abs(J.upper));
  const Joint& leader = model.variableJoint(J.mimic);
  return std::max(std::abs(J.mimic_multiplier * leader.lower + J.mimic_offset),
                  std::abs(J.mimic_multiplier * leader.upper + J.mimic_offset));
}

}  // namespace

LinkMotionBounds::LinkMotionBounds(const RobotModel& model) : variables_(model.variableCount()) {
  const auto& links = model.links();
  const auto& joints = model.joints();
  offset_.assign(links.size(), Eigen::VectorXd::Zero(variables_));
  lever_.assign(links.size(), Eigen::VectorXd::Zero(variables_));
  reach_.assign(links.size(), 0.0);
  for (std::size_t l = 0; l < links.size(); ++l) {
    const Link& L = links[l];
    if (L.hasCollision()) reach_[l] = L.sphere_center.norm() + L.sphere_radius;
    // Walk up to the root; `rho` bounds |o_J - o_L| for the joint J met next: J's
    // origin is its child link's frame origin, on J's axis.
    double rho = 0;
    for (int link = int(l); links[link].parent_joint >= 0;) {
      const Joint& J = joints[links[link].parent_joint];
      const int v = J.variable >= 0 ? J.variable : J.mimic;
      const double m = J.variable >= 0 ? 1.0 : std::abs(J.mimic_multiplier);
      double prismatic_stroke = 0;
      if (J.type != JointType::kFixed && v >= 0) {
        if (J.type == JointType::kPrismatic) {
          offset_[l][v] += m;
          prismatic_stroke = stroke(model, J);
        } else {
          offset_[l][v] += m * rho;
          lever_[l][v] += m;
        }
      }
      rho += J.X_PJ.p.norm() + prismatic_stroke;
      link = J.parent;
    }
  }
}

double LinkMotionBounds::displacement(int link, const Eigen::VectorXd& dq_abs, double reach) const {
  REGRIP_CHECK(dq_abs.size() == variables_, "joint change of another robot");
  return dq_abs.dot(offset_[link]) + reach * dq_abs.dot(lever_[link]);
}

}  // namespace regrip::robot
