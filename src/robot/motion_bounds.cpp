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
  chain_.assign(links.size(), {});
  sphere_center_.assign(links.size(), Eigen::Vector3d::Zero());
  sphere_radius_.assign(links.size(), 0.0);
  for (std::size_t l = 0; l < links.size(); ++l) {
    const Link& L = links[l];
    if (L.hasCollision()) reach_[l] = L.sphere_center.norm() + L.sphere_radius;
    sphere_center_[l] = L.sphere_center;
    sphere_radius_[l] = L.hasCollision() ? L.sphere_radius : 0.0;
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
        chain_[l].push_back({J.child, v, m, rho, J.type == JointType::kPrismatic, J.axis});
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

double LinkMotionBounds::displacementFrom(const Workspace& start, int link, const Eigen::VectorXd& dq_abs,
                                          const Eigen::Vector3d& center_W, double radius, double reach) const {
  REGRIP_CHECK(dq_abs.size() == variables_, "joint change of another robot");
  double D = 0;
  double below = 0;  // bound on the body's motion relative to the joint met next
  for (const ChainJoint& J : chain_[link]) {
    const double turn = J.m * dq_abs[J.variable];
    if (J.prismatic) {
      D += turn;
      below += turn;
      continue;
    }
    const Frame& X_WJ = start.X_WL[J.child];
    const Eigen::Vector3d axis_W = X_WJ.R * J.axis;
    const double from_axis = (center_W - X_WJ.p).cross(axis_W).norm() + radius;
    const double fixed = J.rho + reach;
    D += turn * std::min(fixed, from_axis + below);
    below += turn * fixed;
  }
  return D;
}

double LinkMotionBounds::displacementFrom(const Workspace& start, int link, const Eigen::VectorXd& dq_abs) const {
  return displacementFrom(start, link, dq_abs, start.X_WL[link].p + start.X_WL[link].R * sphere_center_[link],
                          sphere_radius_[link], reach_[link]);
}

}  // namespace regrip::robot
