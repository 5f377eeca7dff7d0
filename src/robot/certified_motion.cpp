// RobotCollisionChecker::certify: the robot's pairs as a collision::CertifiablePath
// (docs/collision.md, "Certified motion"): FCL distances at states, the link
// displacement bounds of motion_bounds.hpp between them.
#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/fcl_frame.hpp"
#include "regrip/core/error.hpp"
#include "regrip/core/interpolation.hpp"
#include "regrip/robot/collision.hpp"

namespace regrip::robot {

using detail::fclDistance;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

class RobotPathSystem : public collision::CertifiablePath {
 public:
  RobotPathSystem(const RobotCollisionChecker& c, const RobotPath& path, const Configuration& X_WR)
      : c_(c), model_(*c.model_), path_(path), X_WR_(X_WR), ws_(model_) {
    const int n = int(path.q.size());
    REGRIP_CHECK(n >= 1, "a robot path needs at least one state");
    for (const auto& q : path.q) REGRIP_CHECK(q.size() == model_.variableCount(), "robot path of another robot");
    has_object_ = !path.object.empty();
    if (has_object_) {
      REGRIP_CHECK(c.object_.has_value(), "the checker's world has no movable object");
      REGRIP_CHECK(int(path.object.size()) == n, "one object pose per state");
      REGRIP_CHECK(int(path.holding.size()) == n - 1 && int(path.carrier.size()) == n - 1 &&
                       int(path.X_TO.size()) == n - 1,
                   "holding, carrier and X_TO are per segment");
      object_reach_ = c.object_->center.norm() + c.object_->radius;
    }
    for (const auto& [a, b] : model_.selfCollisionPairs()) pairs_.push_back({Kind::kSelf, a, b});
    for (int l : c.collision_links_)
      for (int e = 0; e < int(c.env_.size()); ++e) pairs_.push_back({Kind::kEnvironment, l, e});
    if (has_object_) {
      for (int l : c.collision_links_) pairs_.push_back({Kind::kObject, l, -1});
      for (int e = 0; e < int(c.env_.size()); ++e) pairs_.push_back({Kind::kObjectEnvironment, -1, e});
    }
    delta_.assign(model_.links().size(), 0.0);
    moves_.assign(pairs_.size(), 1);
    if (path.start_checked) {
      std::fill(moves_.begin(), moves_.end(), 0);
      for (int k = 0; k < segmentCount(); ++k)
        for (int p = 0; p < pairCount(); ++p)
          if (!moves_[p] && displacement(k, p) > 0) moves_[p] = 1;
    }
  }

  int pairCount() const override { return int(pairs_.size()); }
  int segmentCount() const override { return int(path_.q.size()) - 1; }

  bool checked(int k, int p) const override {
    if (!moves_[p]) return false;  // still as at the checked first state
    const Pair& pr = pairs_[p];
    if (pr.kind != Kind::kObject) return true;
    for (std::size_t a = 0; a < c_.arm_touch_links_.size(); ++a)
      if (path_.holding[k].has(int(a)) &&
          std::binary_search(c_.arm_touch_links_[a].begin(), c_.arm_touch_links_[a].end(), pr.a))
        return false;
    return true;
  }

  bool continuesFrom(int k, int p) const override {
    const Kind kind = pairs_[p].kind;
    if (k == 0 || (kind != Kind::kObject && kind != Kind::kObjectEnvironment)) return true;
    // The object's pose at a junction comes from the carrier's FK or from the
    // stored pose: where the way it is computed changes, measure afresh.
    const int a = path_.carrier[k - 1], b = path_.carrier[k];
    if (a != b) return false;
    return a < 0 || (path_.X_TO[k - 1].p == path_.X_TO[k].p && path_.X_TO[k - 1].q.coeffs() == path_.X_TO[k].q.coeffs());
  }

  double displacement(int k, int p) const override {
    bounds(k);
    const Pair& pr = pairs_[p];
    switch (pr.kind) {
      case Kind::kSelf:
        return delta_[pr.a] + delta_[pr.b];
      case Kind::kEnvironment:
        return delta_[pr.a];
      case Kind::kObject:
        return delta_[pr.a] + delta_object_;
      case Kind::kObjectEnvironment:
        return delta_object_;
    }
    return kInf;
  }

  void setState(int k, double s) override {
    const Eigen::VectorXd &qa = path_.q[k], &qb = path_.q[k + 1];
    ws_.q = s >= 1 ? qb : s <= 0 ? qa : Eigen::VectorXd(qa + s * (qb - qa));
    updateKinematics(model_, X_WR_, ws_);
    if (!has_object_) return;
    const int carrier = path_.carrier[k];
    const Configuration X_WO = carrier >= 0 ? ws_.X_WL[model_.arm(carrier).tip_link].configuration() * path_.X_TO[k]
                                            : interpolate(path_.object[k], path_.object[k + 1], s);
    X_WO_ = Frame(X_WO);
    object_center_W_ = X_WO_.p + X_WO_.R * c_.object_->center;
  }

  double separation(int p, double enough) override {
    const Pair& pr = pairs_[p];
    const auto& links = model_.links();
    switch (pr.kind) {
      case Kind::kSelf: {
        const Link &La = links[pr.a], &Lb = links[pr.b];
        const double lb = (ws_.sphere_W[pr.a] - ws_.sphere_W[pr.b]).norm() - La.sphere_radius - Lb.sphere_radius;
        if (lb >= enough) return lb;
        double d = kInf;
        for (const auto& ga : La.collision)
          for (const auto& gb : Lb.collision)
            d = std::min(d, detail::primitivesDistance(ga, ws_.X_WL[pr.a] * Frame(ga.X_LG), gb,
                                                       ws_.X_WL[pr.b] * Frame(gb.X_LG), enough));
        return d;
      }
      case Kind::kEnvironment: {
        const auto& body = c_.env_[pr.b];
        return linkToBody(pr.a, body.geom, body.X_WB, body.center, body.radius, enough);
      }
      case Kind::kObject:
        return linkToBody(pr.a, c_.object_->geom, X_WO_, object_center_W_, c_.object_->radius, enough);
      case Kind::kObjectEnvironment: {
        const auto& body = c_.env_[pr.b];
        const double lb = (object_center_W_ - body.center).norm() - c_.object_->radius - body.radius;
        if (lb >= enough) return lb;
        return fclDistance(c_.object_->geom, X_WO_, body.geom, body.X_WB);
      }
    }
    return -kInf;
  }

  std::string pairName(int p) const override {
    const CollisionReport r = report(p);
    return r.a + " with " + r.b;
  }

  CollisionReport report(int p) const {
    const Pair& pr = pairs_[p];
    const auto& links = model_.links();
    const std::string object = c_.object_ ? c_.object_->name : std::string("object");
    switch (pr.kind) {
      case Kind::kSelf:
        return {false, links[pr.a].name, links[pr.b].name};
      case Kind::kEnvironment:
        return {false, links[pr.a].name, c_.env_[pr.b].name};
      case Kind::kObject:
        return {false, links[pr.a].name, object};
      case Kind::kObjectEnvironment:
        return {false, object, c_.env_[pr.b].name};
    }
    return {false, "?", "?"};
  }

 private:
  enum class Kind { kSelf, kEnvironment, kObject, kObjectEnvironment };
  struct Pair {
    Kind kind;
    int a, b;  // links, or a link and an environment body's index
  };

  // The displacement bounds of segment k: every link's, and the object's.
  void bounds(int k) const {
    if (k == bounds_segment_) return;
    bounds_segment_ = k;
    // From the segment's first state (motion_bounds.hpp, displacementFrom).
    const Eigen::VectorXd dq = (path_.q[k + 1] - path_.q[k]).cwiseAbs();
    start_.q = path_.q[k];
    updateKinematics(model_, X_WR_, start_);
    for (int l : c_.collision_links_) delta_[l] = c_.bounds_.displacementFrom(start_, l, dq);
    delta_object_ = 0;
    if (!has_object_) return;
    const int carrier = path_.carrier[k];
    if (carrier >= 0) {
      const int tip = model_.arm(carrier).tip_link;
      const Frame X_WO = start_.X_WL[tip] * Frame(path_.X_TO[k]);
      delta_object_ = c_.bounds_.displacementFrom(start_, tip, dq, X_WO.p + X_WO.R * c_.object_->center,
                                                  c_.object_->radius, path_.X_TO[k].p.norm() + object_reach_);
    } else {
      const Configuration &a = path_.object[k], &b = path_.object[k + 1];
      delta_object_ = (b.p - a.p).norm() + object_reach_ * rotationAngle(a.q.inverse() * b.q);
    }
  }

  double linkToBody(int link, const fcl::CollisionGeometry<double>* geom, const Frame& X_WB, const Eigen::Vector3d& c_W,
                    double radius, double enough) const {
    const Link& L = model_.links()[link];
    const double lb = (ws_.sphere_W[link] - c_W).norm() - L.sphere_radius - radius;
    if (lb >= enough) return lb;
    double d = kInf;
    for (const auto& g : L.collision)
      d = std::min(d, detail::primitiveDistance(g, ws_.X_WL[link] * Frame(g.X_LG), geom, X_WB, enough));
    return d;
  }

  const RobotCollisionChecker& c_;
  const RobotModel& model_;
  const RobotPath& path_;
  Configuration X_WR_;
  Workspace ws_;
  bool has_object_ = false;
  double object_reach_ = 0;
  std::vector<Pair> pairs_;
  std::vector<char> moves_;  // per pair: to be measured (start_checked: a body of it moves)
  Frame X_WO_;
  Eigen::Vector3d object_center_W_ = Eigen::Vector3d::Zero();
  mutable int bounds_segment_ = -1;
  mutable std::vector<double> delta_;
  mutable Workspace start_{model_};  // kinematics at the first state of the bounded segment
  mutable double delta_object_ = 0;
};

RobotPathCertification RobotCollisionChecker::certify(const RobotPath& path, const Configuration& X_WR,
                                                      const collision::CertifyParams& params) const {
  RobotPathSystem system(*this, path, X_WR);
  RobotPathCertification out;
  out.result = collision::certifyPath(system, params);
  if (!out.result.free) out.pair = system.report(out.result.pair);
  return out;
}

RobotPathCertification RobotCollisionChecker::certifyMotion(const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b,
                                                            const Configuration& X_WR, const Configuration* X_WO,
                                                            HoldingArms holding,
                                                            const collision::CertifyParams& params) const {
  RobotPath path;
  path.q = {q_a, q_b};
  path.start_checked = true;
  if (X_WO) {
    path.object = {*X_WO, *X_WO};
    path.holding = {holding};
    path.carrier = {-1};
    path.X_TO = {Configuration()};
  }
  return certify(path, X_WR, params);
}

}  // namespace regrip::robot
