#pragma once
// The robot layer's calls into FCL on its own Frame type (private to src/robot/):
// the transform, the overlap test and the distance, shared by the state checks
// (collision.cpp) and the certified motions (certified_motion.cpp).
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "regrip/robot/kinematics.hpp"

namespace regrip::robot::detail {

inline fcl::Transform3d toFcl(const Frame& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = X.R;
  T.translation() = X.p;
  return T;
}

/// Do the two geometries overlap? The geometry-level fcl::collide keeps no state:
/// safe from many threads.
inline bool fclCollide(const fcl::CollisionGeometry<double>* a, const Frame& X_a,
                       const fcl::CollisionGeometry<double>* b, const Frame& X_b) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a, toFcl(X_a), b, toFcl(X_b), request, result);
  return result.isCollision();
}

/// FCL's distance of two geometries; <= 0 when they overlap.
inline double fclDistance(const fcl::CollisionGeometry<double>* a, const Frame& X_a,
                          const fcl::CollisionGeometry<double>* b, const Frame& X_b) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(a, toFcl(X_a), b, toFcl(X_b), request, result);
  return result.min_distance;
}

}  // namespace regrip::robot::detail
