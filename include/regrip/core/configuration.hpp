#pragma once
// The configuration of the movable object: a rigid pose, position in metres and a
// unit quaternion, expressed in the fixed object's frame (docs/architecture.md,
// "Conventions"). Also used for every other rigid transform in regrip.
#include <Eigen/Geometry>
#include <string>

namespace regrip {

struct Configuration {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();            ///< position [m]
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< orientation, unit norm

  Configuration() = default;
  Configuration(const Eigen::Vector3d& p_, const Eigen::Quaterniond& q_) : p(p_), q(q_) {}

  static Configuration identity() { return {}; }
  static Configuration fromIsometry(const Eigen::Isometry3d& X);
  Eigen::Isometry3d isometry() const;

  /// Composition: (this * other) maps other's frame through this one.
  Configuration operator*(const Configuration& other) const;
  Configuration inverse() const;
  Eigen::Vector3d operator*(const Eigen::Vector3d& point) const { return p + q * point; }

  /// True when all entries are finite and |q| is within `tol` of 1.
  bool isValid(double tol = 1e-6) const;
  std::string str() const;
};

/// Rotation angle of `q` in [0, pi], robust near 0 and pi (uses atan2, not acos).
double rotationAngle(const Eigen::Quaterniond& q);

}  // namespace regrip
