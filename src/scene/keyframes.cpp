#include "regrip/scene/keyframes.hpp"

#include <cmath>
#include <numbers>

namespace regrip::scene {

ChainBuilder::ChainBuilder(std::string name, const Configuration& start, double max_step_rad)
    : max_step_(max_step_rad) {
  chain_.name = std::move(name);
  chain_.frames.push_back(start);
}

ChainBuilder& ChainBuilder::moveTo(const Eigen::Vector3d& p) { return append({p, current().q}); }

ChainBuilder& ChainBuilder::translate(const Eigen::Vector3d& d) { return moveTo(current().p + d); }

ChainBuilder& ChainBuilder::rotateAbout(const Eigen::Vector3d& axis, double angle, const Eigen::Vector3d& pivot) {
  const int n = std::max(1, int(std::ceil(std::abs(angle) / max_step_)));
  const Configuration X0 = current();
  for (int i = 1; i <= n; ++i) {
    const Eigen::Quaterniond R(Eigen::AngleAxisd(angle * i / n, axis.normalized()));
    append({pivot + R * (X0.p - pivot), (R * X0.q).normalized()});
  }
  return *this;
}

ChainBuilder& ChainBuilder::rotate(const Eigen::Vector3d& axis, double angle) {
  const int n = std::max(1, int(std::ceil(std::abs(angle) / (std::numbers::pi / 2) - 1e-9)));
  const Configuration X0 = current();
  for (int i = 1; i <= n; ++i) {
    const Eigen::Quaterniond R(Eigen::AngleAxisd(angle * i / n, axis.normalized()));
    append({X0.p, (R * X0.q).normalized()});
  }
  return *this;
}

ChainBuilder& ChainBuilder::spin(const Eigen::Vector3d& local_axis, double angle) {
  return rotate(current().q * local_axis, angle);
}

ChainBuilder& ChainBuilder::append(const Configuration& X) {
  chain_.frames.push_back(X);
  return *this;
}

ChainBuilder& ChainBuilder::appendReversed(const KeyframeChain& other) {
  for (auto it = other.frames.rbegin(); it != other.frames.rend(); ++it) append(*it);
  return *this;
}

}  // namespace regrip::scene
