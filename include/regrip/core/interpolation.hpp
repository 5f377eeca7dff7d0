#pragma once
// Straight-line motion in SE(3): linear in position, slerp in orientation, both at
// constant speed in the parameter t in [0, 1]. Under the Metric, the distance
// covered from a to interpolate(a, b, t) is t * d(a, b) exactly, because both
// terms of the metric grow linearly in t.
#include <vector>

#include "regrip/core/configuration.hpp"
#include "regrip/core/metric.hpp"

namespace regrip {

Configuration interpolate(const Configuration& a, const Configuration& b, double t);

/// Number of equal steps so that no step is longer than `resolution` under `metric`
/// (at least 1).
int stepsFor(const Metric& metric, const Configuration& a, const Configuration& b, double resolution);

/// The states a motion check visits: a, then every step up to and including b.
std::vector<Configuration> discretize(const Metric& metric, const Configuration& a, const Configuration& b,
                                      double resolution);

}  // namespace regrip
