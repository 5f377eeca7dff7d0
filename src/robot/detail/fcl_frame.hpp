#pragma once
// The robot layer's calls into FCL on its own Frame type (private to src/robot/):
// the transform, the overlap test and the distance, shared by the state checks
// (collision.cpp) and the certified motions (certified_motion.cpp).
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "regrip/robot/kinematics.hpp"
#include "regrip/robot/model.hpp"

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

/// Do two collision primitives overlap? Where one is checked as triangles and has a
/// bound (CollisionPrimitive::bound, its hull), the bounds are tested first: clear
/// bounds mean clear primitives, so the answer is the triangles' own.
inline bool primitivesCollide(const CollisionPrimitive& a, const Frame& X_a, const CollisionPrimitive& b,
                              const Frame& X_b) {
  if ((a.bound || b.bound) && !fclCollide(a.bound ? a.bound.get() : a.fcl.get(), X_a,
                                          b.bound ? b.bound.get() : b.fcl.get(), X_b))
    return false;
  return fclCollide(a.fcl.get(), X_a, b.fcl.get(), X_b);
}

/// The same against a body's geometry (the scene's, the object's).
inline bool primitiveHits(const CollisionPrimitive& a, const Frame& X_a, const fcl::CollisionGeometry<double>* body,
                          const Frame& X_b) {
  if (a.bound && !fclCollide(a.bound.get(), X_a, body, X_b)) return false;
  return fclCollide(a.fcl.get(), X_a, body, X_b);
}

/// A lower bound of two primitives' distance that is exact unless it is at least
/// `enough`: the bounds' distance when that is enough (a hull is never farther than what
/// it contains), else FCL's distance of the primitives themselves.
inline double primitivesDistance(const CollisionPrimitive& a, const Frame& X_a, const CollisionPrimitive& b,
                                 const Frame& X_b, double enough) {
  if (a.bound || b.bound) {
    const double d = fclDistance(a.bound ? a.bound.get() : a.fcl.get(), X_a, b.bound ? b.bound.get() : b.fcl.get(), X_b);
    if (d >= enough) return d;
  }
  return fclDistance(a.fcl.get(), X_a, b.fcl.get(), X_b);
}

/// The same against a body's geometry.
inline double primitiveDistance(const CollisionPrimitive& a, const Frame& X_a, const fcl::CollisionGeometry<double>* body,
                                const Frame& X_b, double enough) {
  if (a.bound) {
    const double d = fclDistance(a.bound.get(), X_a, body, X_b);
    if (d >= enough) return d;
  }
  return fclDistance(a.fcl.get(), X_a, body, X_b);
}

}  // namespace regrip::robot::detail
