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

#include "regrip/collision/certified_motion.hpp"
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
  /// A sphere containing the shape, in the shape's frame (broad phase).
  const Eigen::Vector3d& sphereCenter() const { return sphere_center_; }
  double sphereRadius() const { return sphere_radius_; }
  /// How far the shape reaches from its frame's origin [m]: the r of the bound
  /// |dp| + r dtheta on how far its points move (certified_motion.hpp).
  double reach() const { return reach_; }

 private:
  geometry::Shape shape_;
  std::shared_ptr<const fcl::CollisionGeometry<double>> geom_;
  Eigen::Vector3d sphere_center_ = Eigen::Vector3d::Zero();
  double sphere_radius_ = 0, reach_ = 0;
};

/// FCL's distance between two shapes at the given world poses; <= 0 when they overlap.
double distance(const CollisionShape& a, const Configuration& X_WA, const CollisionShape& b,
                const Configuration& X_WB);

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
  /// Is the straight motion a -> b (core/interpolation.hpp) free at every instant?
  /// The states at `resolution()` are checked first (bisection order: a collision is
  /// refused cheaply); a motion that passes them is then certified
  /// (certified_motion.hpp; docs/collision.md): FCL distances at states and the bound
  /// |dp| + r dtheta between them, r the movable body's reach. a is assumed valid.
  /// Inside the workspace box at both ends, the origin stays inside in between (a
  /// box is convex).
  bool isMotionValid(const Configuration& a, const Configuration& b) const;
  /// The largest fraction t = i / n (n = stepsFor the resolution) such that the motion
  /// up to t is certified free and its state at t valid. 1: the whole motion is.
  double validFraction(const Configuration& a, const Configuration& b) const;
  /// The certification's parameters (the clearance below which bodies touch).
  void setCertifyParams(const CertifyParams& params);
  const CertifyParams& certifyParams() const { return certify_; }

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
  CertifyParams certify_;
  mutable std::atomic<std::uint64_t> state_checks_{0}, motion_checks_{0};
  /// The motion a -> b in n equal steps, its first `segments` of them: the index of
  /// the first step not certified free (`segments` when all are).
  int certifiedSteps(const Configuration& a, const Configuration& b, int n, int segments) const;
};

}  // namespace regrip::collision
