#include "regrip/collision/proximity.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>

#include "detail/fcl_transform.hpp"
#include "regrip/collision/world.hpp"

namespace regrip::collision {

namespace {

using detail::toFcl;

// Enough contacts for every triangle a gripper finger can cross on a dense mesh.
constexpr std::size_t kMaxContacts = 100000;

}  // namespace

Proximity proximity(const fcl::CollisionGeometry<double>& a, const Configuration& X_WA,
                    const fcl::CollisionGeometry<double>& b, const Configuration& X_WB) {
  const fcl::Transform3d T_a = toFcl(X_WA), T_b = toFcl(X_WB);
  // The geometry-level fcl::collide and fcl::distance keep no state: safe from many threads.
  fcl::CollisionRequestd request(kMaxContacts, /*enable_contact=*/true);
  fcl::CollisionResultd result;
  fcl::collide(&a, T_a, &b, T_b, request, result);
  Proximity p;
  if (result.isCollision()) {
    for (std::size_t i = 0; i < result.numContacts(); ++i)
      p.depth = std::max(p.depth, result.getContact(i).penetration_depth);
    return p;
  }
  fcl::DistanceRequestd drequest;
  fcl::DistanceResultd dresult;
  fcl::distance(&a, T_a, &b, T_b, drequest, dresult);
  p.distance = std::max(0.0, dresult.min_distance);
  return p;
}

Proximity proximity(const fcl::CollisionGeometry<double>& a, const Configuration& X_WA, const CollisionShape& b,
                    const Configuration& X_WB) {
  return proximity(a, X_WA, *b.fcl(), X_WB);
}

bool collide(const fcl::CollisionGeometry<double>& a, const Configuration& X_WA, const CollisionShape& b,
             const Configuration& X_WB) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a, toFcl(X_WA), b.fcl(), toFcl(X_WB), request, result);
  return result.isCollision();
}

}  // namespace regrip::collision
