#pragma once
// The only source of randomness in regrip: a seeded 64-bit Mersenne Twister.
// Same seed, same sequence, on every machine (we avoid std:: distributions, whose
// output is implementation-defined, and derive every variate from raw 64-bit draws).
#include <cstdint>
#include <random>

#include "regrip/core/configuration.hpp"

namespace regrip {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  std::uint64_t next() { return engine_(); }
  double uniform01();                    ///< in [0, 1)
  double uniform(double lo, double hi);  ///< in [lo, hi)
  int uniformInt(int lo, int hi);        ///< in [lo, hi], inclusive
  double gaussian();                     ///< standard normal (Box-Muller)
  Eigen::Vector3d unitVector();          ///< uniform on the sphere
  Eigen::Quaterniond unitQuaternion();   ///< uniform on SO(3) (Shoemake)
  /// Uniform position in the box [lo, hi] and uniform orientation.
  Configuration configuration(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
  /// A derived, independent seed (for per-run or per-thread generators).
  std::uint64_t split() { return next() ^ 0x9E3779B97F4A7C15ULL; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace regrip
