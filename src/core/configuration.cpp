#include "regrip/core/configuration.hpp"

#include <cmath>
#include <sstream>

namespace regrip {

Configuration Configuration::fromIsometry(const Eigen::Isometry3d& X) {
  return {X.translation(), Eigen::Quaterniond(X.rotation()).normalized()};
}

Eigen::Isometry3d Configuration::isometry() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = p;
  return X;
}

Configuration Configuration::operator*(const Configuration& o) const { return {p + q * o.p, (q * o.q).normalized()}; }

Configuration Configuration::inverse() const {
  const Eigen::Quaterniond qi = q.conjugate();
  return {-(qi * p), qi};
}

bool Configuration::isValid(double tol) const {
  return p.allFinite() && q.coeffs().allFinite() && std::abs(q.norm() - 1.0) <= tol;
}

std::string Configuration::str() const {
  std::ostringstream s;
  s.precision(6);
  s << "p=[" << p.x() << ", " << p.y() << ", " << p.z() << "] q(wxyz)=[" << q.w() << ", " << q.x() << ", " << q.y()
    << ", " << q.z() << "]";
  return s.str();
}

double rotationAngle(const Eigen::Quaterniond& q) {
  // angle = 2 atan2(|v|, |w|): exact near 0 and pi, and independent of the sign of q.
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

}  // namespace regrip
