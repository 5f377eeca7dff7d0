#pragma once
// The collision world of the object level: fixed bodies (the fixed object, its
// stand, obstacles) at fixed poses, and one movable body whose pose is the
// configuration being checked. Built on FCL (BVH meshes with OBBRSS, exact box
// primitives). All queries are const and thread-safe; the check counters are
// atomic so benchmarks can report them.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "regrip/core/configuration.hpp"
#include "regrip/core/metric.hpp"
#include "regrip/geometry/mesh.hpp"

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace regrip::collision {

/// A shape prepared for FCL. Shared read-only between worlds (copies are cheap).
class CollisionShape {
 public:
  explicit CollisionShape(const geometry::Shape& shape);
  const geometry::Shape& shape() const { return shape_; }
  const fcl::CollisionGeometry<double>* fcl() const { return geom_.get(); }

 private:
  geometry::Shape shape_;
  std::shared_ptr<const fcl::CollisionGeometry<double>> geom_;
};

/// True when the two shapes at the given world poses overlap (FCL narrow phase).
bool collide(const CollisionShape& a, const Configuration& X_WA, const CollisionShape& b, const Configuration& X_WB);

struct Body {
  std::string name;
  std::shared_ptr<const CollisionShape> shape;
  Configuration X_WB;        ///< pose of the body in the world (fixed bodies)
  bool is_obstacle = false;  ///< an environment obstacle rather than part of the fixed object
};

/// Why a state is invalid.
/// Why a state of the movable object is valid or not (CollisionWorld::check).
struct StateReport {
  enum class Reason { kFree, kCollision, kWorkspaceBounds, kNotFinite };
  bool valid = true;  ///< reason == kFree
  Reason reason = Reason::kFree;
  /// kCollision: the name of the first fixed body hit. Otherwise toString(reason)
  /// ("workspace bounds", "not finite"; empty when free), so a message can print
  /// it; branch on `reason`, never on this text.
  std::string hit;
};

/// "", "collision", "workspace bounds", "not finite".
const char* toString(StateReport::Reason reason);

class CollisionWorld {
 public:
  /// @param resolution  motion-check step, in metric units (see core/metric.hpp)
  CollisionWorld(Metric metric, double resolution);
  CollisionWorld(const CollisionWorld& other);
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// @throws std::logic_error on a duplicate name.
  void addFixed(const std::string& name, const geometry::Shape& shape, const Configuration& X_WB,
                bool is_obstacle = false);
  void setMovable(const std::string& name, const geometry::Shape& shape);
  /// The pair (movable, body) is never reported as colliding.
  void allowCollision(const std::string& body);
  /// Bounds on the movable body's origin; outside them a state is invalid.
  void setWorkspace(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

  const Metric& metric() const { return metric_; }
  double resolution() const { return resolution_; }
  const std::vector<Body>& fixedBodies() const { return fixed_; }
  const Body& movable() const { return movable_; }
  /// The bodies given to allowCollision.
  const std::set<std::string>& allowedCollisions() const { return allowed_; }
  const Eigen::Vector3d& workspaceMin() const { return ws_lo_; }
  const Eigen::Vector3d& workspaceMax() const { return ws_hi_; }

  /// Is the movable body at X_WM free of every fixed body and inside the workspace?
  bool isValid(const Configuration& X_WM) const { return check(X_WM).valid; }
  StateReport check(const Configuration& X_WM) const;
  /// Is the straight motion a -> b (core/interpolation.hpp) valid at every step of
  /// at most `resolution()`? The end state b is checked, a is assumed valid.
  /// Steps are visited in bisection order, so a collision is usually found early.
  bool isMotionValid(const Configuration& a, const Configuration& b) const;
  /// The largest fraction t in [0, 1] such that every step of a -> b up to t is
  /// valid (states visited in order from a). 1 means the whole motion is valid.
  double validFraction(const Configuration& a, const Configuration& b) const;

  std::uint64_t stateChecks() const { return state_checks_.load(std::memory_order_relaxed); }
  std::uint64_t motionChecks() const { return motion_checks_.load(std::memory_order_relaxed); }
  void resetCounters() const;

 private:
  Metric metric_;
  double resolution_;
  std::vector<Body> fixed_;
  Body movable_;
  std::set<std::string> allowed_;
  Eigen::Vector3d ws_lo_, ws_hi_;
  mutable std::atomic<std::uint64_t> state_checks_{0}, motion_checks_{0};
};

}  // namespace regrip::collision
