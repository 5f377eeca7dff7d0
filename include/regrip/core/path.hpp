#pragma once
// Piecewise-straight paths of configurations (a roadmap path, an object path of a
// plan): each segment is the straight motion of core/interpolation.hpp, so the
// distance along a segment is linear in its parameter and the length of a path is
// the sum of its segments' metric lengths.
#include <vector>

#include "regrip/core/configuration.hpp"
#include "regrip/core/metric.hpp"

namespace regrip {

/// Metric length of the polyline `path` (0 for fewer than two points).
double pathLength(const Metric& metric, const std::vector<Configuration>& path);

/// The configuration `s` [metric units] along the polyline, clamped to its ends.
/// @throws std::logic_error for an empty path.
Configuration pointAlong(const Metric& metric, const std::vector<Configuration>& path, double s);

}  // namespace regrip
