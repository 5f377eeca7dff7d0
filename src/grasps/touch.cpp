#include "regrip/grasps/touch.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "regrip/collision/proximity.hpp"
#include "regrip/core/error.hpp"
#include "regrip/geometry/ray_cast.hpp"
#include "regrip/robot/workspace.hpp"

namespace regrip::grasps {

namespace {

std::string mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", metres * 1e3);
  return buf;
}

bool fingertipSunk(const LinkTouch& l, const TouchTolerance& t) { return l.inside || l.depth > t.max_depth; }
bool fingertipOff(const LinkTouch& l, const TouchTolerance& t) { return !l.inside && l.gap > t.max_gap; }
bool bodyHits(const LinkTouch& l) { return l.inside || l.gap <= 0; }

}  // namespace

const char* toString(GraspTouch::Status status) {
  switch (status) {
    case GraspTouch::Status::kTouching:
      return "touching";
    case GraspTouch::Status::kGap:
      return "gap";
    case GraspTouch::Status::kSunk:
      return "sunk";
    case GraspTouch::Status::kCollision:
      return "collision";
  }
  return "?";
}

std::string GraspTouch::describe(const robot::RobotModel& model, const TouchTolerance& t) const {
  if (ok()) return "touching";
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : "; ") + part; };
  for (const LinkTouch& l : links) {
    const std::string& name = model.links()[std::size_t(l.link)].name;
    if (l.fingertip && l.inside)
      add("fingertip " + name + " is inside the object, " + mm(l.gap) + " from its surface");
    else if (l.fingertip && l.depth > t.max_depth)
      add("fingertip " + name + " sinks " + mm(l.depth) + " into the object (at most " + mm(t.max_depth) + ")");
    else if (l.fingertip && l.gap > t.max_gap)
      add("fingertip " + name + " is " + mm(l.gap) + " from the object (at most " + mm(t.max_gap) + ")");
    else if (!l.fingertip && bodyHits(l))
      add(name + (l.inside ? " is inside the object" : " overlaps the object by " + mm(l.depth)) +
          " (only fingertips may touch it)");
  }
  return s;
}

std::vector<GripperLinkPose> gripperInTool(const robot::RobotModel& model, int arm_index, double opening) {
  const robot::Arm& arm = model.arm(arm_index);
  robot::Workspace ws(model);
  ws.q = model.defaultVariables();
  if (arm.gripper_variable >= 0) ws.q[arm.gripper_variable] = arm.joint_per_opening * opening;
  robot::updateKinematics(model, Configuration::identity(), ws);
  const Configuration X_TR = ws.X_WL[std::size_t(arm.tip_link)].configuration().inverse();
  std::vector<GripperLinkPose> out;
  auto add = [&](int l, bool fingertip) {
    if (!model.links()[std::size_t(l)].hasCollision()) return;
    for (const auto& g : out)
      if (g.link == l) return;
    out.push_back({l, fingertip, X_TR * ws.X_WL[std::size_t(l)].configuration()});
  };
  for (int l : arm.touch_links) add(l, true);
  for (int l : robot::gripperLinks(model, arm_index)) add(l, false);
  return out;
}

bool gripperOverlaps(const robot::RobotModel& model, const std::vector<GripperLinkPose>& gripper,
                     const collision::CollisionShape& object, const Configuration& X_OT) {
  for (const auto& g : gripper) {
    const Configuration X_OL = X_OT * g.X_TL;
    for (const auto& p : model.links()[std::size_t(g.link)].collision)
      if (collision::collide(*p.fcl, X_OL * p.X_LG, object, Configuration::identity())) return true;
  }
  return false;
}

GraspTouch touchAt(const robot::RobotModel& model, int arm_index, const collision::CollisionShape& object,
                   const geometry::Mesh* object_mesh, const Configuration& X_OT, double opening,
                   const TouchTolerance& tolerance) {
  GraspTouch r;
  r.arm = arm_index;
  const auto gripper = gripperInTool(model, arm_index, opening);
  // Each finger's opening direction (in the tool frame): where it moves as the
  // gripper opens. How far it must move that way to be clear is how deep it sank
  // (FCL's own contact depths against a mesh are per triangle: a facet wholly inside
  // a finger reports its distance to the finger's nearest face, not the sink).
  const auto wider = gripperInTool(model, arm_index, opening + 0.001);
  for (std::size_t k = 0; k < gripper.size(); ++k) {
    const GripperLinkPose& g = gripper[k];
    const robot::Link& link = model.links()[std::size_t(g.link)];
    const Configuration X_OL = X_OT * g.X_TL;
    LinkTouch t;
    t.link = g.link;
    t.fingertip = g.fingertip;
    t.gap = std::numeric_limits<double>::infinity();
    for (const auto& p : link.collision) {
      const collision::Proximity px = collision::proximity(*p.fcl, X_OL * p.X_LG, object, Configuration::identity());
      t.gap = std::min(t.gap, px.distance);
    }
    const Eigen::Vector3d u_T = wider[k].X_TL.p - g.X_TL.p;
    if (t.gap <= 0 && g.fingertip && u_T.norm() > 1e-9) {
      const Eigen::Vector3d u_O = X_OT.q * u_T.normalized();
      auto hits = [&](double s) {
        const Configuration X(X_OL.p + s * u_O, X_OL.q);
        for (const auto& p : link.collision)
          if (collision::collide(*p.fcl, X * p.X_LG, object, Configuration::identity())) return true;
        return false;
      };
      double lo = 0, hi = 0.001;
      while (hits(hi) && hi < 1.0) lo = hi, hi *= 2;
      for (int i = 0; i < 30 && hi - lo > 1e-6; ++i) (hits(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
      t.depth = hi;
    } else if (t.gap <= 0) {
      for (const auto& p : link.collision)
        t.depth =
            std::max(t.depth, collision::proximity(*p.fcl, X_OL * p.X_LG, object, Configuration::identity()).depth);
    }
    // Apart from every triangle yet inside: wholly sunk in the object (a body in a
    // closed mesh crosses no triangle, collision::Proximity).
    if (t.gap > 0 && object_mesh) t.inside = geometry::containsPoint(*object_mesh, X_OL * link.sphere_center);
    r.links.push_back(t);
  }

  bool sunk = false, off = false, hit = false;
  for (const LinkTouch& l : r.links) {
    if (l.fingertip) {
      r.max_gap = std::max(r.max_gap, l.inside ? 0.0 : l.gap);
      r.max_depth = std::max(r.max_depth, l.inside ? std::max(l.gap, l.depth) : l.depth);
      sunk |= fingertipSunk(l, tolerance);
      off |= fingertipOff(l, tolerance);
    } else {
      hit |= bodyHits(l);
    }
  }
  r.status = sunk  ? GraspTouch::Status::kSunk
             : off ? GraspTouch::Status::kGap
             : hit ? GraspTouch::Status::kCollision
                   : GraspTouch::Status::kTouching;
  return r;
}

int TouchReport::failures() const {
  return int(std::count_if(checks.begin(), checks.end(), [](const GraspTouchCheck& c) { return !c.touch.ok(); }));
}

const GraspTouchCheck* TouchReport::firstFailure() const {
  for (const auto& c : checks)
    if (!c.touch.ok()) return &c;
  return nullptr;
}

double TouchReport::maxGap() const {
  double m = 0;
  for (const auto& c : checks) m = std::max(m, c.touch.max_gap);
  return m;
}

double TouchReport::maxDepth() const {
  double m = 0;
  for (const auto& c : checks) m = std::max(m, c.touch.max_depth);
  return m;
}

TouchReport checkTouch(const GraspSet& set, const robot::RobotModel& model, const geometry::Shape& object) {
  const collision::CollisionShape shape(object);
  const geometry::Mesh* mesh = object.mesh && object.mesh->isWatertight() ? object.mesh.get() : nullptr;
  TouchReport report;
  report.tolerance = set.touch;
  for (std::size_t i = 0; i < set.grasps.size(); ++i) {
    const Grasp& g = set.grasps[i];
    for (int a = 0; a < int(model.arms().size()); ++a) {
      const robot::Arm& arm = model.arm(a);
      if (!g.forArm(arm.name) || arm.touch_links.empty()) continue;
      report.checks.push_back({int(i), touchAt(model, a, shape, mesh, g.grasp_pose, g.opening, set.touch)});
    }
  }
  return report;
}

void requireTouch(const TouchReport& report, const GraspSet& set, const robot::RobotModel& model) {
  const GraspTouchCheck* c = report.firstFailure();
  if (!c) return;
  const Grasp& g = set.grasps[std::size_t(c->grasp)];
  std::string others;
  if (const int n = report.failures(); n > 1) others = " (" + std::to_string(n - 1) + " more grasp-arm pairs fail)";
  throw InputError(set.file.string(), "grasps[" + std::to_string(c->grasp) + "]",
                   "grasp '" + g.id + "' does not fit object '" + set.object + "' for arm '" +
                       model.arm(c->touch.arm).name + "': " + c->touch.describe(model, report.tolerance) + others +
                       " (docs/robot.md, \"The touch check\")");
}

}  // namespace regrip::grasps
