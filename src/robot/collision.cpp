#include "regrip/robot/collision.hpp"

#include <algorithm>

#include "detail/fcl_frame.hpp"
#include "regrip/core/error.hpp"

namespace regrip::robot {


namespace {

// Bounding sphere of a mesh's vertices (centre of the bounding box; not minimal,
// only conservative).
std::pair<Eigen::Vector3d, double> boundingSphere(const geometry::Mesh& m) {
  const auto [lo, hi] = m.bounds();
  const Eigen::Vector3d c = 0.5 * (lo + hi);
  double r = 0;
  for (const auto& v : m.vertices) r = std::max(r, (v - c).norm());
  return {c, r};
}

const RobotModel& nonNull(const std::shared_ptr<const RobotModel>& model) {
  REGRIP_CHECK(model != nullptr, "no robot model");
  return *model;
}

}  // namespace

HoldingArms HoldingArms::with(int arm) const {
  REGRIP_CHECK(arm >= 0 && arm < 32, "arm index outside [0, 32) in HoldingArms");
  return HoldingArms{mask | (1u << arm)};
}

bool linksCollide(const RobotModel& model, const Workspace& ws, int a, int b) {
  for (const auto& pa : model.links()[a].collision) {
    const Frame X_a = ws.X_WL[a] * Frame(pa.X_LG);
    for (const auto& pb : model.links()[b].collision)
      if (detail::primitivesCollide(pa, X_a, pb, ws.X_WL[b] * Frame(pb.X_LG))) return true;
  }
  return false;
}

RobotCollisionChecker::RobotCollisionChecker(std::shared_ptr<const RobotModel> model,
                                             const collision::CollisionWorld& world)
    : model_(std::move(model)), bounds_(nonNull(model_)) {
  for (const auto& b : world.fixedBodies()) {
    const auto [c, r] = boundingSphere(*b.shape->shape().mesh);
    env_shapes_.push_back(b.shape);
    env_.push_back({b.name, b.shape->fcl(), Frame(b.X_WB), b.X_WB * c, r});
  }
  if (world.movable().shape) {
    object_shape_ = world.movable().shape;
    const auto [c, r] = boundingSphere(*object_shape_->shape().mesh);
    object_ = Body{world.movable().name, object_shape_->fcl(), Frame(), c, r};
  }
  const auto& links = model_->links();
  for (std::size_t l = 0; l < links.size(); ++l)
    if (links[l].hasCollision()) collision_links_.push_back(int(l));
  for (const auto& arm : model_->arms()) {
    std::vector<char> moves(links.size(), 0);
    for (int l : arm.moved_links) moves[l] = 1;
    arm_moves_link_.push_back(std::move(moves));
    std::vector<int> touch = arm.touch_links;
    std::sort(touch.begin(), touch.end());
    arm_touch_links_.push_back(std::move(touch));
  }
  REGRIP_CHECK(model_->arms().size() <= 32, "HoldingArms holds at most 32 arms");
}

bool RobotCollisionChecker::linkHits(const Workspace& ws, int link, const Body& body, const Frame& X_WB,
                                     const Eigen::Vector3d& c_W) const {
  const Link& L = model_->links()[link];
  const double r = L.sphere_radius + body.radius;
  if ((ws.sphere_W[link] - c_W).squaredNorm() > r * r) return false;
  for (const auto& p : L.collision)
    if (detail::primitiveHits(p, ws.X_WL[link] * Frame(p.X_LG), body.geom, X_WB)) return true;
  return false;
}

CollisionReport RobotCollisionChecker::check(const Workspace& ws, const Configuration* X_WO, HoldingArms holding,
                                             int moving_arm) const {
  const auto& links = model_->links();
  const std::vector<char>* moves = moving_arm >= 0 ? &arm_moves_link_.at(moving_arm) : nullptr;
  // Self-collision: pairs not on the allowed list (model.hpp), only those the moving
  // arm can change.
  for (const auto& [a, b] : model_->selfCollisionPairs()) {
    if (moves && !(*moves)[a] && !(*moves)[b]) continue;
    const double r = links[a].sphere_radius + links[b].sphere_radius;
    if ((ws.sphere_W[a] - ws.sphere_W[b]).squaredNorm() > r * r) continue;
    if (linksCollide(*model_, ws, a, b)) return {false, links[a].name, links[b].name};
  }
  for (int l : collision_links_) {
    if (moves && !(*moves)[l]) continue;
    for (const auto& body : env_)
      if (linkHits(ws, l, body, body.X_WB, body.center)) return {false, links[l].name, body.name};
  }
  if (X_WO && object_) {
    const Frame X_WO_f(*X_WO);
    const Eigen::Vector3d c_W = X_WO_f.p + X_WO_f.R * object_->center;
    // A link is exempt only as a touch link of an arm that holds the object: the
    // palm and the upper arm of a holding arm are checked like any other link.
    auto touching = [&](int l) {
      for (std::size_t a = 0; a < arm_touch_links_.size(); ++a)
        if (holding.has(int(a)) && std::binary_search(arm_touch_links_[a].begin(), arm_touch_links_[a].end(), l))
          return true;
      return false;
    };
    for (int l : collision_links_) {
      if (!holding.empty() && touching(l)) continue;
      if (linkHits(ws, l, *object_, X_WO_f, c_W)) return {false, links[l].name, object_->name};
    }
  }
  return {};
}

CollisionReport RobotCollisionChecker::checkEnvironment(const Workspace& ws) const {
  for (int l : collision_links_)
    for (const auto& body : env_)
      if (linkHits(ws, l, body, body.X_WB, body.center)) return {false, model_->links()[l].name, body.name};
  return {};
}

}  // namespace regrip::robot
