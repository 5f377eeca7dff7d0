#pragma once
// Kinematics of one arm chain, from its base link to its tool frame: forward
// kinematics and the geometric Jacobian with fixed-size Eigen types (no heap, no
// virtual calls), so IK (ik.hpp) can afford thousands of evaluations a millisecond.
// A chain has at most kMaxArmDof actuated joints; a shorter chain is padded with
// inert joints (zero axis, zero range) whose Jacobian columns are zero, so every
// algorithm works on the same 6x7 matrices.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "regrip/core/configuration.hpp"
#include "regrip/core/rng.hpp"

namespace regrip::robot {

inline constexpr int kMaxArmDof = 7;
using ArmVector = Eigen::Matrix<double, kMaxArmDof, 1>;
using ArmJacobian = Eigen::Matrix<double, 6, kMaxArmDof>;

/// A rigid transform as rotation matrix + translation: what FK composes.
struct Frame {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();

  Frame() = default;
  Frame(const Eigen::Matrix3d& R_, const Eigen::Vector3d& p_) : R(R_), p(p_) {}
  explicit Frame(const Configuration& X) : R(X.q.toRotationMatrix()), p(X.p) {}
  Configuration configuration() const { return {p, Eigen::Quaterniond(R).normalized()}; }
  Frame operator*(const Frame& o) const { return {R * o.R, p + R * o.p}; }
};

enum class ChainJointType { kRevolute, kPrismatic, kInert };

/// One actuated joint of a chain: the fixed transform from the previous joint's
/// frame (after its motion) to this joint's frame, then the motion about / along
/// `axis` (unit, in this joint's frame). Fixed URDF joints in between are folded
/// into `X_prev`.
struct ChainJoint {
  std::string name;
  ChainJointType type = ChainJointType::kInert;
  Frame X_prev;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  double lower = 0, upper = 0;  ///< [rad] or [m]
  bool continuous = false;      ///< revolute without limits (lower/upper then -pi, pi for sampling)
};

class KinematicChain {
 public:
  KinematicChain() = default;
  /// @param joints   actuated joints, base to tip (at most kMaxArmDof)
  /// @param X_tip    from the last joint's frame (after its motion) to the tool frame
  /// @throws std::logic_error when there are more than kMaxArmDof joints or limits are inverted.
  KinematicChain(std::vector<ChainJoint> joints, const Frame& X_tip);

  int dof() const { return dof_; }
  const ChainJoint& joint(int i) const { return joints_[i]; }
  /// From the last joint's frame (after its motion) to the tool frame.
  const Frame& tip() const { return X_tip_; }
  /// The first joint's origin in the chain's base frame (the shoulder): no joint
  /// motion moves it.
  Eigen::Vector3d shoulder() const { return dof_ > 0 ? joints_[0].X_prev.p : Eigen::Vector3d::Zero(); }
  /// An upper bound of |tool origin - shoulder| over all joint values [m]: the
  /// distances between consecutive joint origins and to the tool (a rotation about
  /// a joint does not move its origin), plus every prismatic stroke. A tool target
  /// further away has no IK solution -- proven without running IK.
  double reach() const;
  const ArmVector& lower() const { return lower_; }  ///< continuous joints: -inf
  const ArmVector& upper() const { return upper_; }  ///< continuous joints: +inf

  /// Tool frame in the chain's base frame.
  Frame forward(const ArmVector& q) const;
  /// Tool frame and the geometric Jacobian in the base frame: rows 0-2 the linear
  /// velocity of the tool origin, rows 3-5 the angular velocity, per unit joint rate.
  Frame forward(const ArmVector& q, ArmJacobian& J) const;
  Configuration pose(const ArmVector& q) const { return forward(q).configuration(); }

  /// q clamped into the limits (continuous joints untouched, inert joints set to 0).
  ArmVector clamp(const ArmVector& q) const;
  bool withinLimits(const ArmVector& q, double tol = 1e-9) const;
  /// Uniform within the limits; continuous joints uniform in [-pi, pi).
  ArmVector random(Rng& rng) const;
  /// The middle of every range (continuous joints 0).
  ArmVector middle() const;

 private:
  int dof_ = 0;
  std::array<ChainJoint, kMaxArmDof> joints_{};
  Frame X_tip_;
  ArmVector lower_ = ArmVector::Zero(), upper_ = ArmVector::Zero();
};

/// Rotation vector (axis * angle, angle in [0, pi]) of R_a * R_b^T: the rotation
/// taking b to a, in the common frame. Used as IK's orientation error.
Eigen::Vector3d rotationError(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

}  // namespace regrip::robot
