#pragma once
// The one SE(3) metric of regrip (docs/architecture.md, "Conventions"):
//   d(a, b) = |p_a - p_b| + L * angle(R_a^-1 R_b)
// with L a characteristic length of the movable object (its radius), in metres.
// When the object's frame origin is at its centre and every point of the object
// lies within L of it, d(a, b) bounds the displacement of any point of the
// object along the interpolated motion a -> b; that is why motion checks step at
// a fixed metric resolution (see interpolation.hpp, collision/world.hpp).
#include "regrip/core/configuration.hpp"

namespace regrip {

class Metric {
 public:
  /// @throws std::logic_error unless L > 0 and finite.
  explicit Metric(double L);
  double L() const { return L_; }
  double operator()(const Configuration& a, const Configuration& b) const;
  double translation(const Configuration& a, const Configuration& b) const { return (a.p - b.p).norm(); }
  double rotation(const Configuration& a, const Configuration& b) const;

 private:
  double L_;
};

}  // namespace regrip
