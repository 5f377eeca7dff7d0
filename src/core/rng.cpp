#include "regrip/core/rng.hpp"

#include <cmath>
#include <numbers>

namespace regrip {

double Rng::uniform01() {
  // 53 random bits -> a double in [0, 1), identical on every platform.
  return double(next() >> 11) * 0x1.0p-53;
}

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

int Rng::uniformInt(int lo, int hi) {
  const std::uint64_t span = std::uint64_t(std::int64_t(hi) - lo) + 1;
  return lo + int(next() % span);  // modulo bias is negligible for spans << 2^64
}

double Rng::gaussian() {
  double u1 = uniform01();
  while (u1 <= 0.0) u1 = uniform01();
  const double u2 = uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

Eigen::Vector3d Rng::unitVector() {
  const double z = uniform(-1.0, 1.0);
  const double phi = uniform(0.0, 2.0 * std::numbers::pi);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

Eigen::Quaterniond Rng::unitQuaternion() {
  // K. Shoemake, "Uniform random rotations", Graphics Gems III.
  const double u1 = uniform01(), u2 = uniform01(), u3 = uniform01();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double t2 = 2.0 * std::numbers::pi * u2, t3 = 2.0 * std::numbers::pi * u3;
  return Eigen::Quaterniond(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3));
}

Configuration Rng::configuration(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Eigen::Vector3d p;
  for (int i = 0; i < 3; ++i) p[i] = uniform(lo[i], hi[i]);
  return {p, unitQuaternion()};
}

}  // namespace regrip
