#include "regrip/robot/kinematics.hpp"

#include <cmath>
#include <limits>

#include "regrip/core/error.hpp"

namespace regrip::robot {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Rotation by `angle` about the unit `axis` (Rodrigues' formula).
inline Eigen::Matrix3d axisRotation(const Eigen::Vector3d& a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  Eigen::Matrix3d R;
  R << c + t * a.x() * a.x(), t * a.x() * a.y() - s * a.z(), t * a.x() * a.z() + s * a.y(),  //
      t * a.x() * a.y() + s * a.z(), c + t * a.y() * a.y(), t * a.y() * a.z() - s * a.x(),   //
      t * a.x() * a.z() - s * a.y(), t * a.y() * a.z() + s * a.x(), c + t * a.z() * a.z();
  return R;
}

}  // namespace

KinematicChain::KinematicChain(std::vector<ChainJoint> joints, const Frame& X_tip) : X_tip_(X_tip) {
  REGRIP_CHECK(int(joints.size()) <= kMaxArmDof, "a chain has at most kMaxArmDof actuated joints");
  dof_ = int(joints.size());
  for (int i = 0; i < dof_; ++i) {
    ChainJoint& j = joints[i];
    REGRIP_CHECK(j.type != ChainJointType::kInert, "chain joints must be revolute or prismatic");
    REGRIP_CHECK(j.axis.norm() > 0.5, "joint axis must be non-zero");
    j.axis.normalize();
    if (j.continuous) {
      lower_[i] = -kInf;
      upper_[i] = kInf;
    } else {
      REGRIP_CHECK(j.lower <= j.upper, "joint limits inverted: " + j.name);
      lower_[i] = j.lower;
      upper_[i] = j.upper;
    }
    joints_[i] = std::move(j);
  }
  // Padding: inert joints with a zero axis give zero Jacobian columns and stay at 0.
  for (int i = dof_; i < kMaxArmDof; ++i) joints_[i] = ChainJoint{};
}

Frame KinematicChain::forward(const ArmVector& q) const {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i = 0; i < dof_; ++i) {
    const ChainJoint& j = joints_[i];
    p += R * j.X_prev.p;
    R = R * j.X_prev.R;
    if (j.type == ChainJointType::kRevolute)
      R = R * axisRotation(j.axis, q[i]);
    else
      p += R * (j.axis * q[i]);
  }
  return {R * X_tip_.R, p + R * X_tip_.p};
}

Frame KinematicChain::forward(const ArmVector& q, ArmJacobian& J) const {
  // One pass: record each joint's world axis and origin, then the columns once the
  // tool position is known (z_i x (p_tool - o_i) for a revolute joint, z_i for a
  // prismatic one).
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, kMaxArmDof> z, o;
  for (int i = 0; i < dof_; ++i) {
    const ChainJoint& j = joints_[i];
    p += R * j.X_prev.p;
    R = R * j.X_prev.R;
    z[i] = R * j.axis;
    o[i] = p;
    if (j.type == ChainJointType::kRevolute)
      R = R * axisRotation(j.axis, q[i]);
    else
      p += z[i] * q[i];
  }
  const Frame X{R * X_tip_.R, p + R * X_tip_.p};
  J.setZero();
  for (int i = 0; i < dof_; ++i) {
    if (joints_[i].type == ChainJointType::kRevolute) {
      J.block<3, 1>(0, i) = z[i].cross(X.p - o[i]);
      J.block<3, 1>(3, i) = z[i];
    } else {
      J.block<3, 1>(0, i) = z[i];
    }
  }
  return X;
}

ArmVector KinematicChain::clamp(const ArmVector& q) const {
  ArmVector r = q;
  for (int i = 0; i < kMaxArmDof; ++i) r[i] = i < dof_ ? std::min(std::max(q[i], lower_[i]), upper_[i]) : 0.0;
  return r;
}

bool KinematicChain::withinLimits(const ArmVector& q, double tol) const {
  for (int i = 0; i < dof_; ++i)
    if (!(q[i] >= lower_[i] - tol && q[i] <= upper_[i] + tol)) return false;
  return true;
}

ArmVector KinematicChain::random(Rng& rng) const {
  ArmVector q = ArmVector::Zero();
  for (int i = 0; i < dof_; ++i)
    q[i] = joints_[i].continuous ? rng.uniform(-M_PI, M_PI) : rng.uniform(lower_[i], upper_[i]);
  return q;
}

ArmVector KinematicChain::middle() const {
  ArmVector q = ArmVector::Zero();
  for (int i = 0; i < dof_; ++i) q[i] = joints_[i].continuous ? 0.0 : 0.5 * (lower_[i] + upper_[i]);
  return q;
}

Eigen::Vector3d rotationError(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  const Eigen::Quaterniond e(R_a * R_b.transpose());
  // log map of the unit quaternion, taking the short way (w >= 0).
  const double sign = e.w() < 0 ? -1.0 : 1.0;
  const Eigen::Vector3d v = sign * e.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // first order: angle ~ 2 |v|
  return (2.0 * std::atan2(s, sign * e.w()) / s) * v;
}

double KinematicChain::reach() const {
  double r = X_tip_.p.norm();
  for (int i = 0; i < dof_; ++i) {
    if (i > 0) r += joints_[i].X_prev.p.norm();
    if (joints_[i].type == ChainJointType::kPrismatic)
      r += std::max(std::abs(joints_[i].lower), std::abs(joints_[i].upper));
  }
  return r;
}

}  // namespace regrip::robot
