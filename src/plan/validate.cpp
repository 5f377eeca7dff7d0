#include "regrip/plan/validate.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "regrip/core/error.hpp"
#include "regrip/collision/proximity.hpp"
#include "regrip/core/interpolation.hpp"
#include "regrip/robot/motion_bounds.hpp"
#include "regrip/robot/workspace.hpp"

namespace regrip::plan {

namespace {

using robot::Frame;

constexpr const char* kKindNames[] = {"none",         "object_collision", "robot_collision",    "self_collision",
                                      "robot_object", "joint_limit",      "velocity",           "joint_jump",
                                      "not_at_start", "not_at_goal",      "not_held",           "handoff_without_both",
                                      "regrasp",      "hold_mismatch",    "object_moved_unheld",
                                      "ends_holding", "gripper_not_closed", "touch",            "gripper_motion",
                                      "time",         "acceleration"};

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

fcl::Transform3d toFcl(const Frame& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = X.R;
  T.translation() = X.p;
  return T;
}

// FCL's distance of two geometries; <= 0 when they overlap.
double fclDistance(const fcl::CollisionGeometry<double>* a, const Frame& X_a, const fcl::CollisionGeometry<double>* b,
                   const Frame& X_b) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(a, toFcl(X_a), b, toFcl(X_b), request, result);
  return result.min_distance;
}

// FCL's distance of a robot collision primitive to a geometry, exact unless at least
// `enough`: a primitive checked as triangles is first measured by its hull (its `bound`,
// never farther than the triangles it contains).
double primitiveDistance(const robot::CollisionPrimitive& a, const Frame& X_a, const fcl::CollisionGeometry<double>* b,
                         const Frame& X_b, double enough, const fcl::CollisionGeometry<double>* b_bound = nullptr) {
  if (a.bound || b_bound) {
    const double d = fclDistance(a.bound ? a.bound.get() : a.fcl.get(), X_a, b_bound ? b_bound : b, X_b);
    if (d >= enough) return d;
  }
  return fclDistance(a.fcl.get(), X_a, b, X_b);
}

// A body of the environment (or the object), with a bounding sphere in its own frame
// so most link-body pairs never reach FCL's narrow phase.
struct Body {
  std::string name;
  const fcl::CollisionGeometry<double>* geom = nullptr;
  Frame X_WB;  // environment bodies; the object's pose changes per state
  Eigen::Vector3d center_B = Eigen::Vector3d::Zero();
  double radius = 0;
};

Body makeBody(const std::string& name, const collision::CollisionShape& shape, const Configuration& X_WB) {
  Body b{name, shape.fcl(), Frame(X_WB)};
  const geometry::Shape& s = shape.shape();
  if (s.mesh && !s.mesh->vertices.empty()) {
    const auto [lo, hi] = s.mesh->bounds();
    b.center_B = 0.5 * (lo + hi);
    for (const auto& v : s.mesh->vertices) b.radius = std::max(b.radius, (v - b.center_B).norm());
  } else {
    b.radius = 0.5 * s.box_size.norm();
  }
  b.radius = b.radius * (1 + 1e-9) + 1e-9;
  return b;
}

double angleBetween(const Configuration& a, const Configuration& b) { return rotationAngle(a.q.inverse() * b.q); }

// The plan's polyline as the certifier sees it (collision/certified_motion.hpp): the
// object against the scene, every link against the scene, the self-collision
// pairs, every link against the object -- the validator's own FK and bodies.
class PlanPath : public collision::CertifiablePath {
 public:
  enum class Kind { kObjectScene, kLinkScene, kSelf, kLinkObject };
  struct Pair {
    Kind kind;
    int a, b;  // links or body indices, by kind
  };
  struct Stretch {
    int carrier = -1;                 // arm whose tool carries the object, -1: it rests
    Configuration X_TO;               // the object in the carrier's tool frame
    std::vector<char> touch_allowed;  // per arm: its touch links may touch the object
  };

  PlanPath(const Plan& plan, const robot::RobotModel& model, const Configuration& X_WR, const std::vector<Body>& env,
           const Body& object, const std::vector<int>& links, const std::vector<std::vector<char>>& touches,
           std::vector<Stretch> stretches, int segments, bool first_state_only)
      : plan_(plan),
        model_(model),
        X_WR_(X_WR),
        env_(env),
        object_(object),
        touches_(touches),
        stretches_(std::move(stretches)),
        segments_(segments),
        first_only_(first_state_only),
        bounds_(model),
        ws_(model) {
    for (int e = 0; e < int(env.size()); ++e) pairs_.push_back({Kind::kObjectScene, -1, e});
    for (int l : links)
      for (int e = 0; e < int(env.size()); ++e) pairs_.push_back({Kind::kLinkScene, l, e});
    for (const auto& [a, b] : model.selfCollisionPairs()) pairs_.push_back({Kind::kSelf, a, b});
    for (int l : links) pairs_.push_back({Kind::kLinkObject, l, -1});
    object_reach_ = object.center_B.norm() + object.radius;
    delta_.assign(model.links().size(), 0.0);
  }

  const Pair& pair(int p) const { return pairs_[p]; }
  int pairCount() const override { return int(pairs_.size()); }
  int segmentCount() const override { return segments_; }
  bool checked(int k, int p) const override {
    const Pair& pr = pairs_[p];
    if (pr.kind != Kind::kLinkObject) return true;
    for (std::size_t arm = 0; arm < touches_.size(); ++arm)
      if (stretches_[k].touch_allowed[arm] && touches_[arm][pr.a]) return false;
    return true;
  }
  bool continuesFrom(int k, int p) const override {
    const Kind kind = pairs_[p].kind;
    if (kind != Kind::kObjectScene && kind != Kind::kLinkObject) return true;
    const Stretch &a = stretches_[k - 1], &b = stretches_[k];
    return a.carrier == b.carrier &&
           (a.carrier < 0 || (a.X_TO.p == b.X_TO.p && a.X_TO.q.coeffs() == b.X_TO.q.coeffs()));
  }
  double displacement(int k, int p) const override {
    bounds(k);
    const Pair& pr = pairs_[p];
    switch (pr.kind) {
      case Kind::kObjectScene:
        return delta_object_;
      case Kind::kLinkScene:
        return delta_[pr.a];
      case Kind::kSelf:
        return delta_[pr.a] + delta_[pr.b];
      case Kind::kLinkObject:
        return delta_[pr.a] + delta_object_;
    }
    return std::numeric_limits<double>::infinity();
  }
  void setState(int k, double s) override {
    const Eigen::VectorXd &qa = point(k).positions, &qb = point(k + 1).positions;
    ws_.q = s >= 1 ? qb : s <= 0 ? qa : Eigen::VectorXd(qa + s * (qb - qa));
    robot::updateKinematics(model_, X_WR_, ws_);
    const Stretch& st = stretches_[k];
    X_WO_ = st.carrier >= 0 ? ws_.X_WL[model_.arm(st.carrier).tip_link] * Frame(st.X_TO)
                            : Frame(interpolate(point(k).object, point(k + 1).object, s));
    c_WO_ = X_WO_.p + X_WO_.R * object_.center_B;
  }
  double separation(int p, double enough) override {
    const Pair& pr = pairs_[p];
    switch (pr.kind) {
      case Kind::kObjectScene: {
        const Body& e = env_[pr.b];
        const double lb = (c_WO_ - (e.X_WB.p + e.X_WB.R * e.center_B)).norm() - object_.radius - e.radius;
        return lb >= enough ? lb : fclDistance(object_.geom, X_WO_, e.geom, e.X_WB);
      }
      case Kind::kLinkScene: {
        const Body& e = env_[pr.b];
        return linkTo(pr.a, e.geom, e.X_WB, e.X_WB.p + e.X_WB.R * e.center_B, e.radius, enough);
      }
      case Kind::kSelf: {
        const robot::Link &La = model_.links()[pr.a], &Lb = model_.links()[pr.b];
        const double lb = (ws_.sphere_W[pr.a] - ws_.sphere_W[pr.b]).norm() - La.sphere_radius - Lb.sphere_radius;
        if (lb >= enough) return lb;
        double d = std::numeric_limits<double>::infinity();
        for (const auto& ga : La.collision)
          for (const auto& gb : Lb.collision)
            d = std::min(d, primitiveDistance(ga, ws_.X_WL[pr.a] * Frame(ga.X_LG), gb.fcl.get(),
                                              ws_.X_WL[pr.b] * Frame(gb.X_LG), enough, gb.bound.get()));
        return d;
      }
      case Kind::kLinkObject:
        return linkTo(pr.a, object_.geom, X_WO_, c_WO_, object_.radius, enough);
    }
    return -1;
  }
  std::string pairName(int p) const override {
    const auto names = bodies(p);
    return names[0] + " with " + names[1];
  }
  std::vector<std::string> bodies(int p) const {
    const Pair& pr = pairs_[p];
    const auto& links = model_.links();
    switch (pr.kind) {
      case Kind::kObjectScene:
        return {object_.name, env_[pr.b].name};
      case Kind::kLinkScene:
        return {links[pr.a].name, env_[pr.b].name};
      case Kind::kSelf:
        return {links[pr.a].name, links[pr.b].name};
      case Kind::kLinkObject:
        return {links[pr.a].name, object_.name};
    }
    return {"?", "?"};
  }

 private:
  const PlanPoint& point(int i) const { return plan_.points[first_only_ ? 0 : i]; }

  // Displacement bounds on stretch k (robot/motion_bounds.hpp): every link's, and
  // the object's -- carried: as a body of the carrier's tool link; at rest: |dp| + r dtheta.
  void bounds(int k) const {
    if (k == bounds_k_) return;
    bounds_k_ = k;
    // From the stretch's first state (displacementFrom: levers measured there).
    const Eigen::VectorXd dq = (point(k + 1).positions - point(k).positions).cwiseAbs();
    start_.q = point(k).positions;
    robot::updateKinematics(model_, X_WR_, start_);
    for (std::size_t l = 0; l < delta_.size(); ++l)
      if (model_.links()[l].hasCollision()) delta_[l] = bounds_.displacementFrom(start_, int(l), dq);
    const Stretch& st = stretches_[k];
    if (st.carrier >= 0) {
      const int tip = model_.arm(st.carrier).tip_link;
      const Frame X_WO = start_.X_WL[tip] * Frame(st.X_TO);
      delta_object_ = bounds_.displacementFrom(start_, tip, dq, X_WO.p + X_WO.R * object_.center_B, object_.radius,
                                               st.X_TO.p.norm() + object_reach_);
    } else {
      const Configuration &a = point(k).object, &b = point(k + 1).object;
      delta_object_ = (b.p - a.p).norm() + object_reach_ * angleBetween(a, b);
    }
  }
  double linkTo(int link, const fcl::CollisionGeometry<double>* geom, const Frame& X_WB, const Eigen::Vector3d& c_W,
                double radius, double enough) const {
    const robot::Link& L = model_.links()[link];
    const double lb = (ws_.sphere_W[link] - c_W).norm() - L.sphere_radius - radius;
    if (lb >= enough) return lb;
    double d = std::numeric_limits<double>::infinity();
    for (const auto& g : L.collision)
      d = std::min(d, primitiveDistance(g, ws_.X_WL[link] * Frame(g.X_LG), geom, X_WB, enough));
    return d;
  }

  const Plan& plan_;
  const robot::RobotModel& model_;
  Configuration X_WR_;
  const std::vector<Body>& env_;
  const Body& object_;
  const std::vector<std::vector<char>>& touches_;
  std::vector<Stretch> stretches_;
  int segments_;
  bool first_only_;  // one stretch from point 0 to itself: that state alone
  robot::LinkMotionBounds bounds_;
  robot::Workspace ws_;
  mutable robot::Workspace start_{model_};  // kinematics at the first state of the bounded stretch
  std::vector<Pair> pairs_;
  double object_reach_ = 0;
  Frame X_WO_;
  Eigen::Vector3d c_WO_ = Eigen::Vector3d::Zero();
  mutable int bounds_k_ = -1;
  mutable std::vector<double> delta_;
  mutable double delta_object_ = 0;
};

class Validator {
 public:
  Validator(const Plan& plan, const ValidationInputs& in, const ValidationParams& params)
      : plan_(plan), in_(in), params_(params), model_(*in.model), ws_(*in.model) {
    checkInputs();
    for (const auto& b : in_.world->fixedBodies()) env_.push_back(makeBody(b.name, *b.shape, b.X_WB));
    const auto& m = in_.world->movable();
    REGRIP_CHECK(m.shape != nullptr, "the collision world has no movable object");
    object_ = makeBody(m.name, *m.shape, Configuration());
    for (std::size_t l = 0; l < model_.links().size(); ++l)
      if (model_.links()[l].hasCollision()) links_.push_back(int(l));
    for (const auto& arm : model_.arms()) {
      std::vector<char> touch(model_.links().size(), 0);
      for (int l : arm.touch_links) touch[l] = 1;
      touches_.push_back(std::move(touch));
    }
    // Holds as (arm index, X_OT) per point.
    for (const auto& p : plan_.points) {
      std::vector<ArmHold> h;
      for (const auto& hold : p.holding) h.push_back({model_.armIndex(hold.arm), in_.grasps.at(hold.grasp), hold});
      std::sort(h.begin(), h.end(), [](const ArmHold& a, const ArmHold& b) { return a.arm < b.arm; });
      holds_.push_back(std::move(h));
    }
    for (std::size_t i = 0; i < holds_.size(); ++i)
      if (!holds_[i].empty()) {
        if (first_hold_ < 0) first_hold_ = int(i);
        last_hold_ = int(i);
      }
    closingRuns();
  }

  ValidationReport run() {
    const int n = int(plan_.points.size());
    int broken = -1;  // the point of the first rule broken
    for (int i = 0; i < n && broken < 0; ++i)
      if (pointRules(i) || (i > 0 && stretchRules(i))) broken = i;
    // Rules of the whole plan come after every stretch's collisions.
    if (broken < 0) {
      const PlanPoint& p = plan_.points.back();
      if (!holds_.back().empty()) {
        fail(ViolationKind::kEndsHolding, n - 1, p.time_from_start,
             "the plan ends with arm " + holds_.back().front().hold.arm + " still holding the object",
             {holds_.back().front().hold.arm, in_.world->movable().name});
        broken = n;
      } else if (first_hold_ < 0 &&
                 !near(p.object, in_.goal, params_.hold_position_tolerance, params_.hold_angle_tolerance)) {
        // Nobody ever holds the object: it stays at the start, which must be the goal.
        fail(ViolationKind::kNotAtGoal, n - 1, p.time_from_start,
             "nobody ever holds the object, and the goal is elsewhere", {in_.world->movable().name});
        broken = n;
      }
    }
    // Collisions on the stretches that end before the first broken rule's point (all
    // when none is broken; at point i the rules come before the stretch (i-1, i]):
    // an earlier collision is the earlier violation.
    const ValidationReport rule = report_;
    report_ = ValidationReport{};
    const int segments = broken < 0 || broken == n ? n - 1 : broken - 1;
    if (broken != 0 && collisions(segments)) return report_;
    report_ = rule;
    report_.states_checked = states_;
    report_.distance_queries = queries_;
    return report_;
  }

 private:
  struct ArmHold {
    int arm;
    Configuration X_OT;
    Hold hold;
  };

  [[noreturn]] void inputError(const std::string& field, const std::string& what) const {
    throw InputError("", field, what);
  }

  void checkInputs() const {
    // Scene, problem, robot, placement and grasp set (identity.hpp); then what the model decides.
    REGRIP_CHECK(in_.identity.robot.name == model_.name(), "the identity inputs are of another robot than the model");
    checkPlanIdentity(plan_, in_.identity);
    if (plan_.joint_names != jointNames(model_))
      inputError("joint_names", "must be the " + std::to_string(model_.variableCount()) + " actuated joints of " +
                                    model_.name() + " in its variable order");
    for (std::size_t i = 0; i < plan_.points.size(); ++i)
      for (std::size_t k = 0; k < plan_.points[i].holding.size(); ++k) {
        const Hold& h = plan_.points[i].holding[k];
        const std::string field = "points[" + std::to_string(i) + "].holding[" + std::to_string(k) + "]";
        if (model_.armIndex(h.arm) < 0) inputError(field + ".arm", "unknown arm '" + h.arm + "'");
        if (!in_.grasps.count(h.grasp) || !in_.grasp_openings.count(h.grasp))
          inputError(field + ".grasp", "unknown grasp '" + h.grasp + "'");
      }
  }

  bool near(const Configuration& a, const Configuration& b, double dp, double da) const {
    return (a.p - b.p).norm() <= dp && angleBetween(a, b) <= da;
  }

  bool fail(ViolationKind kind, int point, double t, std::string what, std::vector<std::string> bodies) {
    report_.valid = false;
    report_.kind = kind;
    report_.point = point;
    report_.time_from_start = t;
    report_.what = std::move(what);
    report_.bodies = std::move(bodies);
    return true;
  }

  void setState(const Eigen::VectorXd& q) {
    ws_.q = q;
    robot::updateKinematics(model_, in_.X_WR, ws_);
  }
  Configuration toolPose(int arm) const { return ws_.X_WL[model_.arm(arm).tip_link].configuration(); }
  bool holdsAt(int i, int arm) const {
    for (const auto& h : holds_[i])
      if (h.arm == arm) return true;
    return false;
  }
  const ArmHold* holdOf(int i, int arm) const {
    for (const auto& h : holds_[i])
      if (h.arm == arm) return &h;
    return nullptr;
  }
  // Whether only `arm`'s gripper joint changes on the stretch (i-1, i].
  bool gripperOnly(int i, int arm) const {
    const int g = model_.arm(arm).gripper_variable;
    if (g < 0) return false;
    const Eigen::VectorXd d = plan_.points[i].positions - plan_.points[i - 1].positions;
    for (int v = 0; v < d.size(); ++v)
      if (v != g && d[v] != 0) return false;
    return d[g] != 0;
  }

  // The closing and opening motions (docs/formats.md, "Plan validation"): a run of
  // stretches on which only one arm's gripper moves, ending where that arm begins to
  // hold or starting where it stops. On them its touch links may touch the object:
  // they close onto it (the touch rule judges where they end) or open off it.
  void closingRuns() {
    const int n = int(plan_.points.size());
    touch_allowed_.assign(std::max(n - 1, 0), std::vector<char>(model_.arms().size(), 0));
    for (int arm = 0; arm < int(model_.arms().size()); ++arm) {
      for (int i = 1; i < n;) {
        if (!gripperOnly(i, arm)) {
          ++i;
          continue;
        }
        int j = i;  // the run is the stretches (i-1, i] .. (j-1, j]
        while (j + 1 < n && gripperOnly(j + 1, arm)) ++j;
        if (holdsAt(j, arm) || holdsAt(i - 1, arm))
          for (int k = i; k <= j; ++k) touch_allowed_[k - 1][arm] = 1;
        i = j + 1;
      }
    }
  }

  // Point rules at point i: joint limits, who holds, the gripper closed, the object
  // at start / goal, the held object at tool pose * grasp^-1, the touch where a hold begins.
  bool pointRules(int i) {
    const PlanPoint& p = plan_.points[i];
    const double t = p.time_from_start;
    for (std::size_t j = 0; j < model_.joints().size(); ++j) {
      const robot::Joint& J = model_.joints()[j];
      if (J.type == robot::JointType::kFixed || J.type == robot::JointType::kContinuous) continue;
      const double v = robot::jointValue(model_, int(j), p.positions);
      if (v < J.lower - params_.limit_tolerance || v > J.upper + params_.limit_tolerance)
        return fail(
            ViolationKind::kJointLimit, i, t,
            "joint " + J.name + " = " + num(v) + " is outside its limits [" + num(J.lower) + ", " + num(J.upper) + "]",
            {J.name});
    }
    const std::string object = in_.world->movable().name;
    const Eigen::Vector3d &lo = in_.world->workspaceMin(), &hi = in_.world->workspaceMax();
    if ((p.object.p.array() < lo.array()).any() || (p.object.p.array() > hi.array()).any())
      return fail(ViolationKind::kObjectCollision, i, t, "the object " + object + " leaves the workspace bounds",
                  {object, "workspace bounds"});
    const bool before = first_hold_ < 0 || i < first_hold_, after = first_hold_ >= 0 && i > last_hold_;
    if (before && !near(p.object, in_.start, params_.hold_position_tolerance, params_.hold_angle_tolerance))
      return fail(ViolationKind::kNotAtStart, i, t,
                  "before the first grasp the object is " + num((p.object.p - in_.start.p).norm() * 1e3) + " mm, " +
                      num(angleBetween(p.object, in_.start) * 180 / M_PI) + " deg from the problem's start",
                  {object});
    if (after && !near(p.object, in_.goal, params_.hold_position_tolerance, params_.hold_angle_tolerance))
      return fail(ViolationKind::kNotAtGoal, i, t,
                  "after the last release the object is " + num((p.object.p - in_.goal.p).norm() * 1e3) + " mm, " +
                      num(angleBetween(p.object, in_.goal) * 180 / M_PI) + " deg from the problem's goal",
                  {object});
    if (!before && !after && holds_[i].empty())
      return fail(ViolationKind::kNotHeld, i, t,
                  "nobody holds the object between the first grasp (point " + std::to_string(first_hold_) +
                      ") and the last release (point " + std::to_string(last_hold_) + ")",
                  {object});
    if (holds_[i].empty()) return false;
    setState(p.positions);
    for (const auto& h : holds_[i]) {
      const robot::Arm& arm = model_.arm(h.arm);
      if (arm.gripper_variable >= 0) {
        const double opening = p.positions[arm.gripper_variable] / arm.joint_per_opening;
        const double want = in_.grasp_openings.at(h.hold.grasp);
        if (std::abs(opening - want) > params_.opening_tolerance)
          return fail(ViolationKind::kGripperNotClosed, i, t,
                      "arm " + h.hold.arm + " holds the object with grasp " + h.hold.grasp + ", but its gripper is " +
                          num(opening * 1e3) + " mm open (the grasp closes to " + num(want * 1e3) + " mm)",
                      {h.hold.arm, h.hold.grasp});
      }
      const Configuration X_WO = toolPose(h.arm) * h.X_OT.inverse();
      const double dp = (X_WO.p - p.object.p).norm(), da = angleBetween(X_WO, p.object);
      if (dp > params_.hold_position_tolerance || da > params_.hold_angle_tolerance)
        return fail(ViolationKind::kHoldMismatch, i, t,
                    "arm " + h.hold.arm + " holds the object with grasp " + h.hold.grasp + ", but the object is " +
                        num(dp * 1e3) + " mm, " + num(da * 180 / M_PI) + " deg from tool pose * grasp^-1",
                    {h.hold.arm, h.hold.grasp, object});
      if ((i == 0 || !holdsAt(i - 1, h.arm)) && touchRule(i, h)) return true;
    }
    return false;
  }

  // Where arm h.arm begins to hold: every fingertip (touch link) within max_gap of
  // the object, none sunk deeper than max_depth. How deep a fingertip sank is how far
  // it must move the way it moves as the gripper opens to be clear of the object
  // (bisection to 1 um on FCL's overlap test): a translation that frees it, so never
  // less than its true penetration depth, and the measure the grasp set's touch
  // check uses (docs/robot.md, "The touch check"). FCL's contact depths between two
  // meshes are per triangle pair and read up to 0.7 mm deeper on the ring.
  bool touchRule(int i, const ArmHold& h) {
    const Frame X_WO(plan_.points[i].object);
    const robot::Arm& arm = model_.arm(h.arm);
    // The fingertips a little more open: their opening directions.
    Eigen::VectorXd q_open = ws_.q;
    if (arm.gripper_variable >= 0) {
      const robot::Joint& G = model_.variableJoint(arm.gripper_variable);
      const double step = 0.001 * arm.joint_per_opening;
      q_open[arm.gripper_variable] = ws_.q[arm.gripper_variable] + step <= G.upper ? ws_.q[arm.gripper_variable] + step
                                                                                   : ws_.q[arm.gripper_variable];
    }
    robot::Workspace open(model_);
    open.q = q_open;
    robot::updateKinematics(model_, in_.X_WR, open);
    for (int l : arm.touch_links) {
      const robot::Link& L = model_.links()[l];
      if (!L.hasCollision()) continue;
      double gap = std::numeric_limits<double>::infinity(), depth = 0;
      for (const auto& g : L.collision) {
        const collision::Proximity pr =
            collision::proximity(*g.fcl, (ws_.X_WL[l] * Frame(g.X_LG)).configuration(), *object_.geom,
                                 X_WO.configuration());
        gap = std::min(gap, pr.distance);
      }
      if (gap <= 0) depth = freeingTranslation(L, ws_.X_WL[l], open.X_WL[l].p - ws_.X_WL[l].p, X_WO);
      if (gap > in_.touch_max_gap)
        return fail(ViolationKind::kTouch, i, plan_.points[i].time_from_start,
                    "arm " + h.hold.arm + " begins to hold with grasp " + h.hold.grasp + ", but fingertip " + L.name +
                        " is " + num(gap * 1e3) + " mm from the object (at most " + num(in_.touch_max_gap * 1e3) +
                        " mm)",
                    {L.name, object_.name});
      if (depth > in_.touch_max_depth)
        return fail(ViolationKind::kTouch, i, plan_.points[i].time_from_start,
                    "arm " + h.hold.arm + " begins to hold with grasp " + h.hold.grasp + ", but fingertip " + L.name +
                        " sinks " + num(depth * 1e3) + " mm into the object (at most " +
                        num(in_.touch_max_depth * 1e3) + " mm)",
                    {L.name, object_.name});
    }
    return false;
  }

  // How far link L (at X_WL) must move along `u` (normalised here) to stop
  // overlapping the object at X_WO; +inf when u is zero or 1 m does not free it.
  double freeingTranslation(const robot::Link& L, const Frame& X_WL, const Eigen::Vector3d& u, const Frame& X_WO) const {
    if (!(u.norm() > 1e-9)) return std::numeric_limits<double>::infinity();
    const Eigen::Vector3d dir = u.normalized();
    const fcl::Transform3d T_O = toFcl(X_WO);
    auto hits = [&](double s) {
      Frame X = X_WL;
      X.p += s * dir;
      for (const auto& g : L.collision) {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(g.fcl.get(), toFcl(X * Frame(g.X_LG)), object_.geom, T_O, request, result);
        if (result.isCollision()) return true;
      }
      return false;
    };
    double lo = 0, hi = 0.001;
    while (hits(hi)) {
      if (hi >= 1.0) return std::numeric_limits<double>::infinity();
      lo = hi, hi *= 2;
    }
    for (int k = 0; k < 30 && hi - lo > 1e-6; ++k) (hits(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    return hi;
  }

  // A point's velocities; zeros (at rest) when the plan gives none.
  Eigen::VectorXd velocities(int i) const {
    const PlanPoint& p = plan_.points[i];
    return p.velocities.size() == p.positions.size() ? p.velocities : Eigen::VectorXd::Zero(p.positions.size());
  }

  // The arms holding at both ends of the stretch (i-1, i]: they carry the object.
  std::vector<ArmHold> carried(int i) const {
    std::vector<ArmHold> out;
    for (const auto& x : holds_[i - 1])
      for (const auto& y : holds_[i])
        if (x.arm == y.arm) out.push_back(y);
    return out;
  }

  // Rules of the stretch (i-1, i]: time, regrasp, hand-off, the object at rest, the
  // grippers, joint jump, velocity.
  bool stretchRules(int i) {
    const PlanPoint &a = plan_.points[i - 1], &b = plan_.points[i];
    const double t = b.time_from_start;
    const std::string object = in_.world->movable().name;
    const auto &ha = holds_[i - 1], &hb = holds_[i];
    const double dt = b.time_from_start - a.time_from_start;
    if (!(dt > 0))
      return fail(ViolationKind::kTime, i, t,
                  "time does not advance from point " + std::to_string(i - 1) + " (" + num(a.time_from_start) +
                      " s) to point " + std::to_string(i) + " (" + num(b.time_from_start) + " s)",
                  {});
    for (const auto& x : ha)
      if (const ArmHold* y = holdOf(i, x.arm); y && x.hold.grasp != y->hold.grasp)
        return fail(ViolationKind::kRegrasp, i, t,
                    "arm " + x.hold.arm + " changes its grasp from " + x.hold.grasp + " to " + y->hold.grasp +
                        " without letting go",
                    {x.hold.arm, x.hold.grasp, y->hold.grasp});
    const std::vector<ArmHold> carriers = carried(i);
    if (!ha.empty() && !hb.empty() && carriers.empty())
      return fail(ViolationKind::kHandoffWithoutBoth, i, t,
                  "the object passes from arm " + ha.front().hold.arm + " to arm " + hb.front().hold.arm +
                      " without a point where both hold it",
                  {ha.front().hold.arm, hb.front().hold.arm, object});
    if (carriers.empty() && !near(a.object, b.object, params_.rest_tolerance, params_.rest_tolerance))
      return fail(ViolationKind::kObjectMovedUnheld, i, t,
                  "the object moves " + num((a.object.p - b.object.p).norm() * 1e3) + " mm, " +
                      num(angleBetween(a.object, b.object) * 180 / M_PI) + " deg while no arm holds it throughout",
                  {object});
    // A gripper moves only where its arm takes or lets go of the object (or is free
    // of it), never while it holds; an arm takes or lets go standing still; two arms
    // that hold at once do not move (no closed-chain motion on a straight joint line).
    for (int arm = 0; arm < int(model_.arms().size()); ++arm) {
      const robot::Arm& A = model_.arm(arm);
      const bool at_a = holdsAt(i - 1, arm), at_b = holdsAt(i, arm);
      const bool arm_moves = std::any_of(A.variables.begin(), A.variables.end(),
                                         [&](int v) { return a.positions[v] != b.positions[v]; });
      const bool gripper_moves =
          A.gripper_variable >= 0 && a.positions[A.gripper_variable] != b.positions[A.gripper_variable];
      if (at_a && at_b && gripper_moves)
        return fail(ViolationKind::kGripperMotion, i, t, "arm " + A.name + "'s gripper moves while it holds the object",
                    {A.name});
      if (at_a != at_b && arm_moves)
        return fail(ViolationKind::kGripperMotion, i, t,
                    "arm " + A.name + " moves while it " + (at_b ? "takes" : "lets go of") + " the object",
                    {A.name});
      if (at_a && at_b && carriers.size() > 1 && arm_moves)
        return fail(ViolationKind::kGripperMotion, i, t,
                    "arm " + A.name + " moves while two arms hold the object", {A.name, object});
    }
    for (std::size_t j = 0; j < model_.joints().size(); ++j) {
      const robot::Joint& J = model_.joints()[j];
      if (J.type == robot::JointType::kFixed) continue;
      const double dq =
          std::abs(robot::jointValue(model_, int(j), b.positions) - robot::jointValue(model_, int(j), a.positions));
      if (J.variable >= 0 && dq > params_.max_joint_jump)
        return fail(ViolationKind::kJointJump, i, t,
                    "joint " + J.name + " moves " + num(dq) + " between points " + std::to_string(i - 1) + " and " +
                        std::to_string(i) + " (at most " + num(params_.max_joint_jump) + ")",
                    {J.name});
    }
    return motionRule(i);
  }

  // The motion of the stretch (i-1, i] as a controller runs it: the cubic Hermite
  // curve of the two points' positions and velocities (docs/formats.md, "Timing").
  // Both velocities must point along the segment (so the curve stays on it, where
  // collisions are certified) without running back; every joint's speed and
  // acceleration on the curve within its limits. The plan starts and ends at rest.
  bool motionRule(int i) {
    const PlanPoint &a = plan_.points[i - 1], &b = plan_.points[i];
    const double t = b.time_from_start, dt = b.time_from_start - a.time_from_start;
    const Eigen::VectorXd va = velocities(i - 1), vb = velocities(i);
    const int last = int(plan_.points.size()) - 1;
    for (int end : {i - 1, i})
      if ((end == 0 || end == last) && velocities(end).cwiseAbs().maxCoeff() > params_.rest_velocity)
        return fail(ViolationKind::kVelocity, end, plan_.points[end].time_from_start,
                    std::string("the plan ") + (end == 0 ? "starts" : "ends") + " with the robot moving (" +
                        num(velocities(end).cwiseAbs().maxCoeff()) + " at point " + std::to_string(end) + ")",
                    {});
    const Eigen::VectorXd d = b.positions - a.positions;
    const double dd = d.squaredNorm();
    // The velocities as multiples of the segment per second: v = lambda d.
    double lambda[2] = {0, 0};
    const Eigen::VectorXd* v[2] = {&va, &vb};
    for (int e = 0; e < 2; ++e) {
      lambda[e] = dd > 0 ? v[e]->dot(d) / dd : 0.0;
      const double off = (*v[e] - lambda[e] * d).norm();
      if (off > params_.rest_velocity + params_.velocity_tolerance * v[e]->norm() || lambda[e] < -1e-12)
        return fail(ViolationKind::kVelocity, i - 1 + e, plan_.points[i - 1 + e].time_from_start,
                    "the velocity at point " + std::to_string(i - 1 + e) + " does not point along the segment " +
                        std::to_string(i - 1) + " -> " + std::to_string(i) + " (" + num(off) +
                        " across it): the motion would leave the straight segment",
                    {});
    }
    if (!(dd > 0)) return false;
    // f(tau) in [0, 1] along the segment, tau = (time - t_a) / dt; m = lambda dt.
    const double m0 = lambda[0] * dt, m1 = lambda[1] * dt;
    // f'(tau) = c2 tau^2 + c1 tau + c0; f''(tau) is linear, its extremes at the ends.
    const double c2 = 3 * m0 + 3 * m1 - 6, c1 = 6 - 4 * m0 - 2 * m1, c0 = m0;
    auto f1 = [&](double x) { return (c2 * x + c1) * x + c0; };
    double fmax = std::max(f1(0), f1(1)), fmin = std::min(f1(0), f1(1));
    if (c2 != 0) {
      const double x = -c1 / (2 * c2);
      if (x > 0 && x < 1) fmax = std::max(fmax, f1(x)), fmin = std::min(fmin, f1(x));
    }
    if (fmin < -1e-9)
      return fail(ViolationKind::kVelocity, i, t,
                  "between points " + std::to_string(i - 1) + " and " + std::to_string(i) +
                      " the motion runs back along the segment (the velocities overshoot it)",
                  {});
    const double f2 = std::max(std::abs(6 - 4 * m0 - 2 * m1), std::abs(-6 + 2 * m0 + 4 * m1));
    // Speeds first (the sharper fault of a too-fast plan), then accelerations.
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t j = 0; j < model_.joints().size(); ++j) {
        const robot::Joint& J = model_.joints()[j];
        if (J.type == robot::JointType::kFixed) continue;
        const double dq =
            std::abs(robot::jointValue(model_, int(j), b.positions) - robot::jointValue(model_, int(j), a.positions));
        if (!(dq > 0)) continue;
        const double speed = dq * fmax / dt, accel = dq * f2 / (dt * dt);
        if (pass == 0 && speed > (1 + params_.velocity_tolerance) * J.velocity)
          return fail(ViolationKind::kVelocity, i, t,
                      "joint " + J.name + " reaches " + num(speed) + " between points " + std::to_string(i - 1) +
                          " and " + std::to_string(i) + ", its limit is " + num(J.velocity),
                      {J.name});
        if (pass == 1 && accel > (1 + params_.velocity_tolerance) * J.acceleration)
          return fail(ViolationKind::kAcceleration, i, t,
                      "joint " + J.name + " accelerates at " + num(accel) + " between points " +
                          std::to_string(i - 1) + " and " + std::to_string(i) + ", its limit is " +
                          num(J.acceleration),
                      {J.name});
      }
    return false;
  }

  // Certified collisions on the first `segments` stretches (point 0 alone when 0).
  bool collisions(int segments) {
    const bool first_only = segments == 0;
    std::vector<PlanPath::Stretch> stretches;
    for (int k = 0; k < std::max(segments, 1); ++k) {
      PlanPath::Stretch st;
      st.touch_allowed.assign(model_.arms().size(), 0);
      if (!first_only) {
        const auto carriers = carried(k + 1);
        if (!carriers.empty()) {
          st.carrier = carriers.front().arm;
          st.X_TO = carriers.front().X_OT.inverse();
        }
        for (const auto& c : carriers) st.touch_allowed[c.arm] = 1;
        for (std::size_t arm = 0; arm < model_.arms().size(); ++arm)
          if (touch_allowed_[k][arm]) st.touch_allowed[arm] = 1;
      } else {
        // A plan of one point: its state alone, as a stretch that goes nowhere.
        for (const auto& h : holds_[0]) st.touch_allowed[h.arm] = 1;
      }
      stretches.push_back(std::move(st));
    }
    PlanPath path(plan_, model_, in_.X_WR, env_, object_, links_, touches_, std::move(stretches),
                  std::max(segments, 1), first_only);
    const collision::Certification c = collision::certifyPath(path, params_.certify);
    states_ = c.states;
    queries_ = c.queries;
    if (c.free) return false;
    const int i = first_only ? 0 : c.s > 0 ? c.segment + 1 : c.segment;
    const PlanPoint &a = plan_.points[first_only ? 0 : c.segment], &b = plan_.points[first_only ? 0 : c.segment + 1];
    const double t = a.time_from_start + c.s * (b.time_from_start - a.time_from_start);
    const auto names = path.bodies(c.pair);
    const std::string where = c.unresolved ? " could not be certified apart" : " hits ";
    std::string what;
    ViolationKind kind = ViolationKind::kNone;
    switch (path.pair(c.pair).kind) {
      case PlanPath::Kind::kObjectScene:
        kind = ViolationKind::kObjectCollision;
        what = "the object " + names[0] + where + names[1];
        break;
      case PlanPath::Kind::kLinkScene:
        kind = ViolationKind::kRobotCollision;
        what = "link " + names[0] + where + names[1];
        break;
      case PlanPath::Kind::kSelf:
        kind = ViolationKind::kSelfCollision;
        what = "link " + names[0] + where + "link " + names[1];
        break;
      case PlanPath::Kind::kLinkObject:
        kind = ViolationKind::kRobotObject;
        what = "link " + names[0] + where + "the object " + names[1];
        break;
    }
    if (!c.unresolved) what += " (" + num(std::max(c.separation, 0.0) * 1e3) + " mm apart at the checked state)";
    fail(kind, i, t, what, names);
    report_.states_checked = states_;
    report_.distance_queries = queries_;
    return true;
  }

  const Plan& plan_;
  const ValidationInputs& in_;
  const ValidationParams& params_;
  const robot::RobotModel& model_;
  robot::Workspace ws_;
  std::vector<Body> env_;
  Body object_;
  std::vector<int> links_;
  std::vector<std::vector<char>> touches_;  // [arm][link]
  std::vector<std::vector<ArmHold>> holds_;
  std::vector<std::vector<char>> touch_allowed_;  // [stretch][arm]: closing or opening onto the object
  int first_hold_ = -1, last_hold_ = -1;
  std::size_t states_ = 0;
  std::uint64_t queries_ = 0;
  ValidationReport report_;
};

}  // namespace

const char* toString(ViolationKind kind) { return kKindNames[int(kind)]; }

std::string ValidationReport::str() const {
  if (valid)
    return "valid: certified free between points (" + std::to_string(states_checked) + " states, " +
           std::to_string(distance_queries) + " distance queries)";
  std::string s = "invalid at t = " + num(time_from_start) + " s (point " + std::to_string(point) +
                  "): " + toString(kind) + ": " + what;
  if (!bodies.empty()) {
    s += " [";
    for (std::size_t k = 0; k < bodies.size(); ++k) s += (k ? ", " : "") + bodies[k];
    s += "]";
  }
  return s;
}

void ValidationParams::validate() const {
  certify.validate();
  for (double v : {opening_tolerance, max_joint_jump, hold_position_tolerance, hold_angle_tolerance, rest_tolerance,
                   limit_tolerance, velocity_tolerance, rest_velocity})
    REGRIP_CHECK(v > 0 && std::isfinite(v), "validation parameters must be positive and finite");
}

ValidationReport validatePlan(const Plan& plan, const ValidationInputs& inputs, const ValidationParams& params) {
  params.validate();
  REGRIP_CHECK(inputs.model != nullptr && inputs.world != nullptr, "validation inputs without a model or world");
  return Validator(plan, inputs, params).run();
}

}  // namespace regrip::plan
