#include "regrip/plan/validate.hpp"

#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "regrip/core/error.hpp"
#include "regrip/core/interpolation.hpp"
#include "regrip/robot/workspace.hpp"

namespace regrip::plan {

namespace {

using robot::Frame;

constexpr const char* kKindNames[] = {"none",         "object_collision", "robot_collision",    "self_collision",
                                      "robot_object", "joint_limit",      "velocity",           "joint_jump",
                                      "not_at_start", "not_at_goal",      "not_held",           "handoff_without_both",
                                      "regrasp",      "hold_mismatch",    "object_moved_unheld"};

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

bool fclCollide(const fcl::CollisionGeometry<double>* a, const Frame& X_a, const fcl::CollisionGeometry<double>* b,
                const Frame& X_b) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a, toFcl(X_a), b, toFcl(X_b), request, result);
  return result.isCollision();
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
  }

  ValidationReport run() {
    const int n = int(plan_.points.size());
    for (int i = 0; i < n; ++i) {
      if (pointRules(i)) break;
      if (i > 0 && stretchRules(i)) break;
      if (collisions(i)) break;
    }
    if (report_.valid && first_hold_ < 0) {
      // Nobody ever holds the object: it stays at the start, which must be the goal.
      const PlanPoint& p = plan_.points.back();
      if (!near(p.object, in_.goal, params_.hold_position_tolerance, params_.hold_angle_tolerance))
        fail(ViolationKind::kNotAtGoal, n - 1, p.time_from_start,
             "nobody ever holds the object, and the goal is elsewhere", {in_.world->movable().name});
    }
    report_.states_checked = states_;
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
    checkPuzzle(plan_, in_.puzzle);
    if (plan_.problem != in_.problem)
      inputError("problem", "the plan solves '" + plan_.problem + "', the inputs are for '" + in_.problem + "'");
    if (plan_.robot != model_.name())
      inputError("robot", "the plan is for robot '" + plan_.robot + "', the puzzle's robot is '" + model_.name() + "'");
    if (plan_.joint_names != jointNames(model_))
      inputError("joint_names", "must be the " + std::to_string(model_.variableCount()) + " actuated joints of " +
                                    model_.name() + " in its variable order");
    for (std::size_t i = 0; i < plan_.points.size(); ++i)
      for (std::size_t k = 0; k < plan_.points[i].holding.size(); ++k) {
        const Hold& h = plan_.points[i].holding[k];
        const std::string field = "points[" + std::to_string(i) + "].holding[" + std::to_string(k) + "]";
        if (model_.armIndex(h.arm) < 0) inputError(field + ".arm", "unknown arm '" + h.arm + "'");
        if (!in_.grasps.count(h.grasp)) inputError(field + ".grasp", "unknown grasp '" + h.grasp + "'");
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

  // Point rules at point i: joint limits, who holds, the object at start / goal, the
  // held object at tool pose * grasp^-1.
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
    if (!holds_[i].empty()) {
      setState(p.positions);
      for (const auto& h : holds_[i]) {
        const Configuration X_WO = toolPose(h.arm) * h.X_OT.inverse();
        const double dp = (X_WO.p - p.object.p).norm(), da = angleBetween(X_WO, p.object);
        if (dp > params_.hold_position_tolerance || da > params_.hold_angle_tolerance)
          return fail(ViolationKind::kHoldMismatch, i, t,
                      "arm " + h.hold.arm + " holds the object with grasp " + h.hold.grasp + ", but the object is " +
                          num(dp * 1e3) + " mm, " + num(da * 180 / M_PI) + " deg from tool pose * grasp^-1",
                      {h.hold.arm, h.hold.grasp, object});
      }
    }
    return false;
  }

  // Rules of the stretch (i-1, i]: regrasp, hand-off, the object at rest, joint jump, velocity.
  bool stretchRules(int i) {
    const PlanPoint &a = plan_.points[i - 1], &b = plan_.points[i];
    const double t = b.time_from_start;
    const std::string object = in_.world->movable().name;
    const auto &ha = holds_[i - 1], &hb = holds_[i];
    bool common = false;
    for (const auto& x : ha)
      for (const auto& y : hb)
        if (x.arm == y.arm) {
          if (x.hold.grasp != y.hold.grasp)
            return fail(ViolationKind::kRegrasp, i, t,
                        "arm " + x.hold.arm + " changes its grasp from " + x.hold.grasp + " to " + y.hold.grasp +
                            " without letting go",
                        {x.hold.arm, x.hold.grasp, y.hold.grasp});
          common = true;
        }
    if (!ha.empty() && !hb.empty() && !common)
      return fail(ViolationKind::kHandoffWithoutBoth, i, t,
                  "the object passes from arm " + ha.front().hold.arm + " to arm " + hb.front().hold.arm +
                      " without a point where both hold it",
                  {ha.front().hold.arm, hb.front().hold.arm, object});
    if ((ha.empty() || hb.empty()) && !near(a.object, b.object, params_.rest_tolerance, params_.rest_tolerance))
      return fail(ViolationKind::kObjectMovedUnheld, i, t,
                  "the object moves " + num((a.object.p - b.object.p).norm() * 1e3) + " mm, " +
                      num(angleBetween(a.object, b.object) * 180 / M_PI) + " deg while nobody holds it",
                  {object});
    const double dt = b.time_from_start - a.time_from_start;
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
      if (std::isfinite(J.velocity) && dq > 0 && (dt <= 0 || dq / dt > (1 + params_.velocity_tolerance) * J.velocity))
        return fail(ViolationKind::kVelocity, i, t,
                    "joint " + J.name + " needs " + (dt > 0 ? num(dq / dt) : std::string("infinite speed")) +
                        " between points " + std::to_string(i - 1) + " and " + std::to_string(i) + ", its limit is " +
                        num(J.velocity),
                    {J.name});
    }
    return false;
  }

  // Collisions at point 0, or at every subdivided state of the stretch (i-1, i].
  bool collisions(int i) {
    const PlanPoint& b = plan_.points[i];
    if (i == 0) return stateCollides(b.positions, b.object, holds_[0], 0, b.time_from_start);
    const PlanPoint& a = plan_.points[i - 1];
    // Arms holding at both ends carry the object in between; the others let it be.
    std::vector<ArmHold> carried;
    for (const auto& x : holds_[i - 1])
      for (const auto& y : holds_[i])
        if (x.arm == y.arm) carried.push_back(y);
    const Metric& metric = in_.world->metric();
    const double dq = (b.positions - a.positions).cwiseAbs().maxCoeff();
    const int steps = std::max({1, int(std::ceil(dq / params_.max_joint_step)),
                                stepsFor(metric, a.object, b.object, in_.world->resolution())});
    for (int k = 1; k <= steps; ++k) {
      const double s = double(k) / steps;
      const Eigen::VectorXd q =
          k == steps ? b.positions : Eigen::VectorXd(a.positions + s * (b.positions - a.positions));
      const double t = a.time_from_start + s * (b.time_from_start - a.time_from_start);
      Configuration X_WO = interpolate(a.object, b.object, s);
      if (k < steps && !carried.empty()) {
        setState(q);
        X_WO = toolPose(carried.front().arm) * carried.front().X_OT.inverse();
        for (std::size_t c = 1; c < carried.size(); ++c) {
          const Configuration other = toolPose(carried[c].arm) * carried[c].X_OT.inverse();
          if ((other.p - X_WO.p).norm() > params_.hold_position_tolerance ||
              angleBetween(other, X_WO) > params_.hold_angle_tolerance)
            return fail(ViolationKind::kHoldMismatch, i, t,
                        "arms " + carried.front().hold.arm + " and " + carried[c].hold.arm +
                            " both hold the object but move apart between points " + std::to_string(i - 1) + " and " +
                            std::to_string(i),
                        {carried.front().hold.arm, carried[c].hold.arm, in_.world->movable().name});
        }
      }
      if (stateCollides(q, X_WO, k == steps ? holds_[i] : carried, i, t)) return true;
    }
    return false;
  }

  bool linkHits(int link, const Body& body, const Frame& X_WB) const {
    const robot::Link& L = model_.links()[link];
    const double r = L.sphere_radius + body.radius;
    if ((ws_.sphere_W[link] - (X_WB.p + X_WB.R * body.center_B)).squaredNorm() > r * r) return false;
    for (const auto& prim : L.collision)
      if (fclCollide(prim.fcl.get(), ws_.X_WL[link] * Frame(prim.X_LG), body.geom, X_WB)) return true;
    return false;
  }

  bool linksHit(int a, int b) const {
    const robot::Link &La = model_.links()[a], &Lb = model_.links()[b];
    const double r = La.sphere_radius + Lb.sphere_radius;
    if ((ws_.sphere_W[a] - ws_.sphere_W[b]).squaredNorm() > r * r) return false;
    for (const auto& pa : La.collision)
      for (const auto& pb : Lb.collision)
        if (fclCollide(pa.fcl.get(), ws_.X_WL[a] * Frame(pa.X_LG), pb.fcl.get(), ws_.X_WL[b] * Frame(pb.X_LG)))
          return true;
    return false;
  }

  bool stateCollides(const Eigen::VectorXd& q, const Configuration& X_WO, const std::vector<ArmHold>& holders, int i,
                     double t) {
    ++states_;
    const std::string& object = in_.world->movable().name;
    const collision::StateReport o = in_.world->check(X_WO);
    if (!o.valid)
      return fail(ViolationKind::kObjectCollision, i, t, "the object " + object + " hits " + o.hit, {object, o.hit});
    setState(q);
    const auto& links = model_.links();
    for (int l : links_)
      for (const auto& body : env_)
        if (linkHits(l, body, body.X_WB))
          return fail(ViolationKind::kRobotCollision, i, t, "link " + links[l].name + " hits " + body.name,
                      {links[l].name, body.name});
    for (const auto& [a, b] : model_.selfCollisionPairs())
      if (linksHit(a, b))
        return fail(ViolationKind::kSelfCollision, i, t, "link " + links[a].name + " hits link " + links[b].name,
                    {links[a].name, links[b].name});
    const Frame X_WO_frame(X_WO);
    for (int l : links_) {
      bool touch = false;
      for (const auto& h : holders) touch = touch || touches_[h.arm][l];
      if (!touch && linkHits(l, object_, X_WO_frame))
        return fail(ViolationKind::kRobotObject, i, t, "link " + links[l].name + " hits the object " + object,
                    {links[l].name, object});
    }
    return false;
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
  int first_hold_ = -1, last_hold_ = -1;
  std::size_t states_ = 0;
  ValidationReport report_;
};

}  // namespace

void checkPuzzle(const Plan& plan, const PuzzleIdentity& puzzle) {
  if (plan.puzzle != puzzle)
    throw InputError("", "puzzle",
                     "the plan is for scene '" + plan.puzzle.scene + "' (geometry " + plan.puzzle.geometry_hash +
                         "), the puzzle's scene is '" + puzzle.scene + "' (geometry " + puzzle.geometry_hash + ")");
}

const char* toString(ViolationKind kind) { return kKindNames[int(kind)]; }

std::string ValidationReport::str() const {
  if (valid) return "valid (" + std::to_string(states_checked) + " states checked)";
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
  for (double v : {max_joint_step, max_joint_jump, hold_position_tolerance, hold_angle_tolerance, rest_tolerance,
                   limit_tolerance, velocity_tolerance})
    REGRIP_CHECK(v > 0 && std::isfinite(v), "validation parameters must be positive and finite");
}

ValidationReport validatePlan(const Plan& plan, const ValidationInputs& inputs, const ValidationParams& params) {
  params.validate();
  REGRIP_CHECK(inputs.model != nullptr && inputs.world != nullptr, "validation inputs without a model or world");
  return Validator(plan, inputs, params).run();
}

}  // namespace regrip::plan
