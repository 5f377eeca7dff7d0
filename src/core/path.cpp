#include "regrip/core/path.hpp"

#include "regrip/core/error.hpp"
#include "regrip/core/interpolation.hpp"

namespace regrip {

double pathLength(const Metric& metric, const std::vector<Configuration>& path) {
  double L = 0;
  for (std::size_t i = 1; i < path.size(); ++i) L += metric(path[i - 1], path[i]);
  return L;
}

Configuration pointAlong(const Metric& metric, const std::vector<Configuration>& path, double s) {
  REGRIP_CHECK(!path.empty(), "empty path");
  if (s <= 0) return path.front();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double d = metric(path[i - 1], path[i]);
    if (s <= d) return d > 0 ? interpolate(path[i - 1], path[i], s / d) : path[i];
    s -= d;
  }
  return path.back();
}

}  // namespace regrip
