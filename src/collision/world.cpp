#include "regrip/collision/world.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <deque>

#include "detail/fcl_transform.hpp"
#include "regrip/core/error.hpp"
#include "regrip/core/interpolation.hpp"

namespace regrip::collision {

namespace {

using detail::toFcl;

// The movable body's straight motion in n equal steps, against the fixed bodies not
// allowed, as the certifier sees it.
class ObjectMotion : public CertifiablePath {
 public:
  ObjectMotion(const CollisionShape& movable, std::vector<const Body*> bodies, const Configuration& a,
               const Configuration& b, int n, int segments)
      : movable_(movable), bodies_(std::move(bodies)), a_(a), b_(b), n_(n), segments_(segments) {
    step_ = ((b.p - a.p).norm() + movable.reach() * rotationAngle(a.q.inverse() * b.q)) / n;
  }
  int pairCount() const override { return int(bodies_.size()); }
  int segmentCount() const override { return segments_; }
  bool checked(int, int) const override { return true; }
  bool continuesFrom(int, int) const override { return true; }
  double displacement(int, int) const override { return step_; }
  void setState(int k, double s) override {
    const double t = (k + s) / n_;
    X_ = t >= 1 ? b_ : interpolate(a_, b_, t);
    c_ = X_.p + X_.q * movable_.sphereCenter();
  }
  double separation(int p, double enough) override {
    const Body& body = *bodies_[p];
    const Eigen::Vector3d c = body.X_WB.p + body.X_WB.q * body.shape->sphereCenter();
    const double lb = (c - c_).norm() - movable_.sphereRadius() - body.shape->sphereRadius();
    return lb >= enough ? lb : distance(movable_, X_, *body.shape, body.X_WB);
  }
  std::string pairName(int p) const override { return bodies_[p]->name; }

 private:
  const CollisionShape& movable_;
  std::vector<const Body*> bodies_;
  Configuration a_, b_, X_;
  Eigen::Vector3d c_ = Eigen::Vector3d::Zero();
  int n_, segments_;
  double step_ = 0;
};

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
  if (shape.kind == geometry::Shape::Kind::kBox) {
    sphere_radius_ = reach_ = 0.5 * shape.box_size.norm() * (1 + 1e-12);
  } else {
    const auto [lo, hi] = shape.mesh->bounds();
    sphere_center_ = 0.5 * (lo + hi);
    for (const auto& v : shape.mesh->vertices) {
      sphere_radius_ = std::max(sphere_radius_, (v - sphere_center_).norm());
      reach_ = std::max(reach_, v.norm());
    }
    sphere_radius_ = sphere_radius_ * (1 + 1e-12) + 1e-12;
    reach_ = reach_ * (1 + 1e-12) + 1e-12;
  }
}

double distance(const CollisionShape& a, const Configuration& X_WA, const CollisionShape& b,
                const Configuration& X_WB) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(a.fcl(), toFcl(X_WA), b.fcl(), toFcl(X_WB), request, result);
  return result.min_distance;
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
      ws_hi_(o.ws_hi_),
      certify_(o.certify_) {}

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

int CollisionWorld::certifiedSteps(const Configuration& a, const Configuration& b, int n, int segments) const {
  std::vector<const Body*> bodies;
  for (const auto& body : fixed_)
    if (!allowed_.count(body.name)) bodies.push_back(&body);
  ObjectMotion motion(*movable_.shape, std::move(bodies), a, b, n, segments);
  const Certification c = certifyPath(motion, certify_);
  state_checks_.fetch_add(c.states, std::memory_order_relaxed);  // each state the certifier placed the body at
  return c.free ? segments : c.segment;
}

bool CollisionWorld::isMotionValid(const Configuration& a, const Configuration& b) const {
  motion_checks_.fetch_add(1, std::memory_order_relaxed);
  if (!isValid(b)) return false;
  const int n = stepsFor(metric_, a, b, resolution_);
  // First the states at the resolution in bisection order (as OMPL's
  // DiscreteMotionValidator): a motion that collides is usually refused there at the
  // price of a few collision queries, far cheaper than distances. Only a motion
  // whose states are all free pays for the certificate between them.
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
  return certifiedSteps(a, b, n, n) == n;
}

double CollisionWorld::validFraction(const Configuration& a, const Configuration& b) const {
  motion_checks_.fetch_add(1, std::memory_order_relaxed);
  const int n = stepsFor(metric_, a, b, resolution_);
  // The first state at the resolution that is not valid (n + 1: none), then the
  // certificate up to the state before it.
  int bad = n + 1;
  for (int i = 1; i <= n && bad > n; ++i)
    if (!isValid(i == n ? b : interpolate(a, b, double(i) / n))) bad = i;
  const int reach = std::min(bad - 1, n);
  return double(certifiedSteps(a, b, n, reach)) / n;
}

void CollisionWorld::setCertifyParams(const CertifyParams& params) {
  params.validate();
  certify_ = params;
}

void CollisionWorld::resetCounters() const {
  state_checks_.store(0);
  motion_checks_.store(0);
}

}  // namespace regrip::collision
