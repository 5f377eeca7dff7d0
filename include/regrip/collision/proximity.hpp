#pragma once
// How far apart two shapes are, or how deep one is in the other (FCL), for checks
// that need a measure and not only a yes or no: the touch check of a grasp set,
// whose fingertips must touch the object without sinking into it (docs/robot.md,
// "The touch check"). Free functions over FCL geometries (the robot's link
// primitives, a CollisionShape's), stateless and thread-safe.
#include "regrip/core/configuration.hpp"

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace regrip::collision {

class CollisionShape;

struct Proximity {
  /// The separation [m] when the shapes are apart; 0 when they touch or overlap.
  double distance = 0;
  /// When they overlap, the penetration depth [m]: the largest depth of FCL's
  /// contacts. Against a mesh FCL reports one contact per triangle crossed, each
  /// with that triangle's own depth (the least translation that frees it), so the
  /// measure is exact for shallow overlaps and a lower bound for deep ones (a body
  /// wholly inside a closed mesh crosses no triangle: it is "apart", see
  /// geometry::containsPoint). 0 when apart.
  double depth = 0;
  bool overlapping() const { return distance <= 0; }
};

/// Distance or penetration of `a` at X_WA and `b` at X_WB (both in one frame W).
Proximity proximity(const fcl::CollisionGeometry<double>& a, const Configuration& X_WA,
                    const fcl::CollisionGeometry<double>& b, const Configuration& X_WB);
Proximity proximity(const fcl::CollisionGeometry<double>& a, const Configuration& X_WA, const CollisionShape& b,
                    const Configuration& X_WB);

/// True when `a` at X_WA and `b` at X_WB overlap (FCL narrow phase, first contact only).
bool collide(const fcl::CollisionGeometry<double>& a, const Configuration& X_WA, const CollisionShape& b,
             const Configuration& X_WB);

}  // namespace regrip::collision
