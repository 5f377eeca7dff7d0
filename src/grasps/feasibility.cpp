#include "regrip/grasps/feasibility.hpp"

#include <algorithm>
#include <cmath>

#include "regrip/core/error.hpp"
#include "regrip/core/interpolation.hpp"

namespace regrip::grasps {

using robot::ArmVector;

void FeasibilityParams::validate() const {
  ik.validate();
  REGRIP_CHECK(collision_free_attempts > 0, "collision_free_attempts must be positive");
}

const char* toString(Stop s) {
  switch (s) {
    case Stop::kEndOfPath:
      return "end of path";
    case Stop::kLimit:
      return "limit";
    case Stop::kNoIk:
      return "no IK";
    case Stop::kCollision:
      return "collision";
    case Stop::kIkJump:
      return "IK jump";
    case Stop::kOutOfReach:
      return "out of reach";
  }
  return "?";
}

GraspChecker::GraspChecker(std::shared_ptr<const robot::RobotModel> model, const Configuration& X_WR,
                           const collision::CollisionWorld& world, GraspSet grasps, FeasibilityParams params)
    : model_(std::move(model)),
      X_WR_(X_WR),
      collision_(model_, world),
      grasps_(std::move(grasps)),
      params_(params),
      metric_(world.metric()),
      resolution_(world.resolution()) {
  params_.validate();
  home_ = model_->defaultVariables();
  const Eigen::VectorXd& q0 = home_;
  for (const auto& arm : model_->arms()) {
    // Arm bases are rigidly attached to the root (checked when the model loads).
    X_BW_.push_back((X_WR_ * model_->linkPose(q0, arm.base_link)).inverse());
    std::vector<char> f(grasps_.grasps.size());
    for (std::size_t g = 0; g < f.size(); ++g) f[g] = grasps_.grasps[g].forArm(arm.name);
    for_arm_.push_back(std::move(f));
  }
}

bool GraspChecker::withinReach(int arm, const Configuration& X_BT) const {
  const auto& chain = model_->arm(arm).chain;
  return (X_BT.p - chain.shoulder()).norm() <= chain.reach();
}

bool GraspChecker::graspForArm(int arm, int grasp) const { return for_arm_.at(arm).at(grasp) != 0; }

Configuration GraspChecker::toolTarget(int arm, int grasp, const Configuration& X_WO) const {
  return X_BW_[arm] * X_WO * grasps_.grasps[grasp].grasp_pose;
}

namespace {

// The context's joint vector in the workspace, and the holding set with `arm` added.
robot::HoldingArms applyContext(const GraspChecker& checker, GraspWorkspace& ws, int arm, const RobotContext& context) {
  REGRIP_CHECK(context.q.size() == 0 || context.q.size() == checker.model().variableCount(),
               "RobotContext::q must be empty or the full joint vector");
  REGRIP_CHECK(!context.holding.has(arm), "the checked arm must not be in the context's holding arms");
  ws.robot.q = context.q.size() == 0 ? checker.homeVariables() : context.q;
  return context.holding.with(arm);
}

}  // namespace

PoseFeasibility checkAtPose(const GraspChecker& checker, GraspWorkspace& ws, int arm, int grasp,
                            const Configuration& X_WO, Rng& rng, const RobotContext& context) {
  REGRIP_CHECK(checker.graspForArm(arm, grasp), "grasp is not for this arm");
  const auto& model = checker.model();
  const auto& chain = model.arm(arm).chain;
  const Configuration target = checker.toolTarget(arm, grasp, X_WO);
  PoseFeasibility out;
  // Most infeasible grasps are simply out of reach: proven here without IK (a
  // failing cold solve runs its whole attempt budget).
  if (!checker.withinReach(arm, target)) {
    out.reason = Stop::kOutOfReach;
    return out;
  }
  const robot::HoldingArms holding = applyContext(checker, ws, arm, context);  // the other arms as in the context
  robot::setGripperOpening(model, arm, checker.grasps().grasps[grasp].opening, ws.robot);
  // The first cold solve starts at the arm's home (natural postures first); each
  // later one from its own random restarts. A redundant arm reaches the same tool
  // pose in many ways, some of them collision-free.
  ArmVector seed = model.arm(arm).home;
  for (int attempt = 0; attempt < checker.params().collision_free_attempts; ++attempt) {
    const robot::IkResult ik = robot::solveIk(chain, target, seed, rng, checker.params().ik);
    seed = chain.random(rng);
    if (!ik.solved()) continue;  // a later attempt may still find one (another budget)
    robot::setArm(model, arm, ik.q, ws.robot);
    robot::updateKinematics(model, checker.robotPose(), ws.robot);
    const robot::CollisionReport c = checker.collision().check(ws.robot, &X_WO, holding);
    if (c.free) {
      out.feasible = true;
      out.q = ik.q;
      return out;
    }
    out.reason = Stop::kCollision;
    out.hit = c;
  }
  return out;
}

PathFeasibility followPath(const GraspChecker& checker, GraspWorkspace& ws, int arm, int grasp,
                           const std::vector<Configuration>& path, double start, const ArmVector& q_start, Rng& rng,
                           double max_distance, const RobotContext& context, FollowedStates* states) {
  REGRIP_CHECK(path.size() >= 1, "empty path");
  REGRIP_CHECK(checker.graspForArm(arm, grasp), "grasp is not for this arm");
  const auto& model = checker.model();
  const auto& chain = model.arm(arm).chain;
  const Metric& metric = checker.metric();
  PathFeasibility out;
  out.q = q_start;
  if (states) {
    states->s.assign(1, std::max(0.0, start));
    states->q.assign(1, q_start);
  }
  if (max_distance <= 0) {
    out.stop = Stop::kLimit;
    return out;
  }
  const robot::HoldingArms holding = applyContext(checker, ws, arm, context);
  robot::setGripperOpening(model, arm, checker.grasps().grasps[grasp].opening, ws.robot);
  double travelled = 0;  // from the start point
  double s0 = 0;         // path distance at the start of segment i
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double seg = metric(path[i - 1], path[i]);
    const double seg_end = s0 + seg;
    if (seg_end <= start) {
      s0 = seg_end;
      continue;
    }
    // The part of this segment after the start point, in equal steps of at most
    // the resolution (core/interpolation.hpp: distance along a segment is linear in t).
    const double t0 = seg > 0 ? std::max(0.0, (start - s0) / seg) : 1.0;
    const Configuration a = t0 > 0 ? interpolate(path[i - 1], path[i], t0) : path[i - 1];
    const double len = seg * (1.0 - t0);
    const int n = stepsFor(metric, a, path[i], checker.resolution());
    for (int k = 1; k <= n; ++k) {
      const double d = travelled + len * k / n;
      const bool at_limit = d >= max_distance;
      const Configuration X_WO = at_limit ? pointAlong(metric, path, start + max_distance)
                                          : (k == n ? path[i] : interpolate(a, path[i], double(k) / n));
      const double here = at_limit ? max_distance : d;
      ++out.states;
      const robot::IkResult ik =
          robot::trackIk(chain, checker.toolTarget(arm, grasp, X_WO), out.q, checker.params().ik);
      if (!ik.solved()) {
        // Tell a jump from no solution at all with a cold solve (paper III-B: the
        // IK solutions should not jump discontinuously).
        const Configuration target = checker.toolTarget(arm, grasp, X_WO);
        if (!checker.withinReach(arm, target)) {
          out.stop = Stop::kOutOfReach;
        } else {
          const auto cold = robot::solveIk(chain, target, out.q, rng, checker.params().ik);
          out.stop = cold.solved() ? Stop::kIkJump : Stop::kNoIk;
        }
        out.distance = travelled + len * (k - 1) / n;
        return out;
      }
      robot::setArm(model, arm, ik.q, ws.robot);
      robot::updateKinematics(model, checker.robotPose(), ws.robot);
      const robot::CollisionReport c = checker.collision().check(ws.robot, &X_WO, holding, arm);
      if (!c.free) {
        out.stop = Stop::kCollision;
        out.hit = c;
        out.distance = travelled + len * (k - 1) / n;
        return out;
      }
      out.q = ik.q;
      if (states) {
        states->s.push_back(start + here);
        states->q.push_back(ik.q);
      }
      if (at_limit) {
        out.stop = Stop::kLimit;
        out.distance = here;
        return out;
      }
    }
    travelled += len;
    s0 = seg_end;
  }
  out.stop = Stop::kEndOfPath;
  out.distance = travelled;
  return out;
}

PathFeasibility followPath(const GraspChecker& checker, GraspWorkspace& ws, int arm, int grasp,
                           const std::vector<Configuration>& path, double start, Rng& rng, double max_distance,
                           const RobotContext& context) {
  const PoseFeasibility at =
      checkAtPose(checker, ws, arm, grasp, pointAlong(checker.metric(), path, start), rng, context);
  if (!at.feasible) {
    PathFeasibility out;
    out.stop = at.reason;
    out.hit = at.hit;
    return out;
  }
  return followPath(checker, ws, arm, grasp, path, start, at.q, rng, max_distance, context);
}

const char* toString(ToolLine l) {
  switch (l) {
    case ToolLine::kApproach:
      return "approach";
    case ToolLine::kRetreat:
      return "retreat";
  }
  return "?";
}

const char* toString(LineStatus s) {
  switch (s) {
    case LineStatus::kOk:
      return "ok";
    case LineStatus::kNoIk:
      return "no IK";
    case LineStatus::kIkJump:
      return "IK jump";
    case LineStatus::kCollision:
      return "collision";
  }
  return "?";
}

ToolLineResult followToolLine(const GraspChecker& checker, GraspWorkspace& ws, int arm, int grasp,
                              const Configuration& X_WO, const ArmVector& q_grasp, ToolLine line, Rng& rng,
                              const RobotContext& context) {
  REGRIP_CHECK(checker.graspForArm(arm, grasp), "grasp is not for this arm");
  const auto& model = checker.model();
  const auto& chain = model.arm(arm).chain;
  const Grasp& g = checker.grasps().grasps[grasp];
  const GripperTranslation& t = line == ToolLine::kApproach ? g.pre_grasp_approach : g.post_grasp_retreat;
  // The tool's offset from its grasp pose per metre along the line, in the tool
  // frame: the approach comes from behind (against its direction), the retreat
  // leaves along its direction.
  const Eigen::Vector3d away = line == ToolLine::kApproach ? Eigen::Vector3d(-t.direction) : t.direction;
  const Configuration X_BT = checker.toolTarget(arm, grasp, X_WO);
  ToolLineResult out;
  out.desired_distance = t.desired_distance;
  out.min_distance = t.min_distance;
  const robot::HoldingArms others = applyContext(checker, ws, arm, context);
  const robot::HoldingArms at_grasp = others;  // applyContext added `arm`: its touch contact at the grasp
  robot::HoldingArms off_grasp = context.holding;
  robot::setGripperOpening(model, arm, g.pre_grasp_opening, ws.robot);
  std::vector<ArmVector> walk{q_grasp};
  auto finish = [&](LineStatus status) {
    out.status = status;
    if (line == ToolLine::kApproach) std::reverse(walk.begin(), walk.end());
    out.waypoints = std::move(walk);
    return out;
  };
  // The grasp state with the gripper open: every pair (the other arms' joints come
  // from the context and were not checked yet), touch contact allowed.
  robot::setArm(model, arm, q_grasp, ws.robot);
  robot::updateKinematics(model, checker.robotPose(), ws.robot);
  if (const auto c = checker.collision().check(ws.robot, &X_WO, at_grasp); !c.free) {
    out.hit = c;
    return finish(LineStatus::kCollision);
  }
  const int n = t.desired_distance > 0 ? std::max(1, int(std::ceil(t.desired_distance / checker.resolution()))) : 0;
  for (int k = 1; k <= n; ++k) {
    const double d = t.desired_distance * k / n;
    const Configuration X_BT_k = X_BT * Configuration(d * away, Eigen::Quaterniond::Identity());
    const robot::IkResult ik = robot::trackIk(chain, X_BT_k, walk.back(), checker.params().ik);
    if (!ik.solved()) {
      const auto cold = robot::solveIk(chain, X_BT_k, walk.back(), rng, checker.params().ik);
      return finish(cold.solved() ? LineStatus::kIkJump : LineStatus::kNoIk);
    }
    robot::setArm(model, arm, ik.q, ws.robot);
    robot::updateKinematics(model, checker.robotPose(), ws.robot);
    // Off the grasp the open gripper may not touch the object; only the pairs this
    // arm changes are new since the grasp state.
    if (const auto c = checker.collision().check(ws.robot, &X_WO, off_grasp, arm); !c.free) {
      out.hit = c;
      return finish(LineStatus::kCollision);
    }
    walk.push_back(ik.q);
    out.distance = d;
  }
  return finish(LineStatus::kOk);
}

}  // namespace regrip::grasps
