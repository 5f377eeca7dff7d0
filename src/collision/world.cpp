#include "regrip/collision/world.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>

#include <deque>

#include "detail/fcl_transform.hpp"
#include "regrip/core/error.hpp"
#include "regrip/core/interpolation.hpp"

namespace regrip::collision {

namespace {

using detail::toFcl;

}  // namespace

CollisionShape::CollisionShape(const geometry::Shape& shape) : shape_(shape) {
  if (shape.kind == geometry::Shape::Kind::kBox) {
    geom_ = std::make_shared<const fcl::Boxd>(shape.box_size);
  } else {
    REGRIP_CHECK(shape.mesh && !shape.mesh->triangles.empty(), "mesh shape without triangles");
    auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Vector3d> pts(shape.mesh->vertices.begin(), shape.mesh->vertices.end());
    std::vector<fcl::Triangle> tris;
    tris.reserve(shape.mesh->triangles.size());
    for (const auto& t : shape.mesh->triangles) tris.emplace_back(t[0], t[1], t[2]);
    bvh->beginModel(int(tris.size()), int(pts.size()));
    bvh->addSubModel(pts, tris);
    bvh->endModel();
    bvh->computeLocalAABB();
    geom_ = std::move(bvh);
  }
}

bool collide(const CollisionShape& a, const Configuration& X_WA, const CollisionShape& b, const Configuration& X_WB) {
  // The geometry-level overload of fcl::collide keeps no state: safe from many threads.
  fcl::CollisionRequestd request;  // first contact only, no contact points
  fcl::CollisionResultd result;
  fcl::collide(a.fcl(), toFcl(X_WA), b.fcl(), toFcl(X_WB), request, result);
  return result.isCollision();
}

CollisionWorld::CollisionWorld(Metric metric, double resolution)
    : metric_(metric),
      resolution_(resolution),
      ws_lo_(Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())),
      ws_hi_(Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity())) {
  REGRIP_CHECK(resolution > 0 && std::isfinite(resolution), "motion-check resolution must be > 0");
}

CollisionWorld::CollisionWorld(const CollisionWorld& o)
    : metric_(o.metric_),
      resolution_(o.resolution_),
      fixed_(o.fixed_),
      movable_(o.movable_),
      allowed_(o.allowed_),
      ws_lo_(o.ws_lo_),
      ws_hi_(o.ws_hi_) {}

void CollisionWorld::addFixed(const std::string& name, const geometry::Shape& shape, const Configuration& X_WB,
                              bool is_obstacle) {
  for (const auto& b : fixed_) REGRIP_CHECK(b.name != name, "duplicate body name '" + name + "'");
  REGRIP_CHECK(name != movable_.name, "body name '" + name + "' is the movable body's");
  fixed_.push_back({name, std::make_shared<const CollisionShape>(shape), X_WB, is_obstacle});
}

void CollisionWorld::setMovable(const std::string& name, const geometry::Shape& shape) {
  movable_ = {name, std::make_shared<const CollisionShape>(shape), Configuration::identity(), false};
}

void CollisionWorld::allowCollision(const std::string& body) { allowed_.insert(body); }

void CollisionWorld::setWorkspace(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  REGRIP_CHECK((lo.array() < hi.array()).all(), "workspace min must be below max");
  ws_lo_ = lo;
  ws_hi_ = hi;
}

const char* toString(StateReport::Reason reason) {
  switch (reason) {
    case StateReport::Reason::kFree:
      return "";
    case StateReport::Reason::kCollision:
      return "collision";
    case StateReport::Reason::kWorkspaceBounds:
      return "workspace bounds";
    case StateReport::Reason::kNotFinite:
      return "not finite";
  }
  return "?";
}

StateReport CollisionWorld::check(const Configuration& X_WM) const {
  using Reason = StateReport::Reason;
  state_checks_.fetch_add(1, std::memory_order_relaxed);
  REGRIP_CHECK(movable_.shape != nullptr, "no movable body");
  if (!X_WM.p.allFinite() || !X_WM.q.coeffs().allFinite())
    return {false, Reason::kNotFinite, toString(Reason::kNotFinite)};
  if ((X_WM.p.array() < ws_lo_.array()).any() || (X_WM.p.array() > ws_hi_.array()).any())
    return {false, Reason::kWorkspaceBounds, toString(Reason::kWorkspaceBounds)};
  for (const auto& b : fixed_) {
    if (allowed_.count(b.name)) continue;
    if (collide(*movable_.shape, X_WM, *b.shape, b.X_WB)) return {false, Reason::kCollision, b.name};
  }
  return {true, Reason::kFree, ""};
}

bool CollisionWorld::isMotionValid(const Configuration& a, const Configuration& b) const {
  motion_checks_.fetch_add(1, std::memory_order_relaxed);
  const int n = stepsFor(metric_, a, b, resolution_);
  if (!isValid(b)) return false;
  // Bisection order over the interior states 1..n-1 (as OMPL's DiscreteMotionValidator).
  std::deque<std::pair<int, int>> q{{1, n - 1}};
  while (!q.empty()) {
    auto [lo, hi] = q.front();
    q.pop_front();
    if (lo > hi) continue;
    const int mid = (lo + hi) / 2;
    if (!isValid(interpolate(a, b, double(mid) / n))) return false;
    q.push_back({lo, mid - 1});
    q.push_back({mid + 1, hi});
  }
  return true;
}

double CollisionWorld::validFraction(const Configuration& a, const Configuration& b) const {
  motion_checks_.fetch_add(1, std::memory_order_relaxed);
  const int n = stepsFor(metric_, a, b, resolution_);
  for (int i = 1; i <= n; ++i)
    if (!isValid(i == n ? b : interpolate(a, b, double(i) / n))) return double(i - 1) / n;
  return 1.0;
}

void CollisionWorld::resetCounters() const {
  state_checks_.store(0);
  motion_checks_.store(0);
}

}  // namespace regrip::collision
