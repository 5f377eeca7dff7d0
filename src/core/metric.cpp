#include "regrip/core/metric.hpp"

#include <cmath>

#include "regrip/core/error.hpp"

namespace regrip {

Metric::Metric(double L) : L_(L) { REGRIP_CHECK(std::isfinite(L) && L > 0.0, "metric length L must be > 0"); }

double Metric::rotation(const Configuration& a, const Configuration& b) const {
  return rotationAngle(a.q.conjugate() * b.q);
}

double Metric::operator()(const Configuration& a, const Configuration& b) const {
  return translation(a, b) + L_ * rotation(a, b);
}

}  // namespace regrip
