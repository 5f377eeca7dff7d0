#include "regrip/core/interpolation.hpp"

#include <cmath>

#include "regrip/core/error.hpp"

namespace regrip {

Configuration interpolate(const Configuration& a, const Configuration& b, double t) {
  // Eigen's slerp takes the shorter arc and is constant-speed in t.
  return {a.p + t * (b.p - a.p), a.q.slerp(t, b.q).normalized()};
}

int stepsFor(const Metric& metric, const Configuration& a, const Configuration& b, double resolution) {
  REGRIP_CHECK(resolution > 0.0, "resolution must be > 0");
  const double d = metric(a, b);
  return std::max(1, static_cast<int>(std::ceil(d / resolution - 1e-12)));
}

std::vector<Configuration> discretize(const Metric& metric, const Configuration& a, const Configuration& b,
                                      double resolution) {
  const int n = stepsFor(metric, a, b, resolution);
  std::vector<Configuration> out;
  out.reserve(n + 1);
  for (int i = 0; i <= n; ++i) out.push_back(i == 0 ? a : i == n ? b : interpolate(a, b, double(i) / n));
  return out;
}

}  // namespace regrip
