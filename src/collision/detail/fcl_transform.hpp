#pragma once
// The one conversion of our poses to FCL's, for the collision layer's sources
// (world.cpp, proximity.cpp): FCL is used only here (docs/architecture.md).
#include <fcl/common/types.h>

#include "regrip/core/configuration.hpp"

namespace regrip::collision::detail {

inline fcl::Transform3d toFcl(const Configuration& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = X.q.toRotationMatrix();
  T.translation() = X.p;
  return T;
}

}  // namespace regrip::collision::detail
