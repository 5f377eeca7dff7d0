#include "regrip/manipulation/extraction.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "regrip/arm_planning/joint_motion.hpp"
#include "regrip/core/error.hpp"

namespace regrip::manipulation {

void ExtractionParams::validate() const {
  arm.validate();
  timing.validate();
  if (!(max_joint_step > 0) || !std::isfinite(max_joint_step))
    throw InputError("", "max_joint_step", "must be a positive number");
  if (!(tool_line_tolerance >= 0) || !std::isfinite(tool_line_tolerance))
    throw InputError("", "tool_line_tolerance", "must be 0 or a positive number");
}

namespace {

using plan::SegmentLabel;

/// An arm on the object with one of its grasps.
struct Holder {
  int arm, grasp;
};

/// The certified motion check of one straight arm motion from a checked state, the
/// object at rest at X (arm_planning's RobotMotionCheck).
arm_planning::RobotMotionCheck certifiedMotion(const grasps::GraspChecker& checker, const Configuration& X,
                                               robot::HoldingArms holding, const collision::CertifyParams& params) {
  return [&checker, X, holding, params](const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b) {
    arm_planning::JointMotionCheck out;
    out.steps = 1;
    // First the states every 0.02 rad, in bisection order, by the boolean check: most
    // motions an OMPL planner proposes that collide are refused there at a fraction of
    // a certificate's price (as CollisionWorld::isMotionValid does for the object).
    {
      const int n = arm_planning::jointSteps(q_a, q_b, 0.02);
      robot::Workspace ws(checker.model());
      std::vector<std::pair<int, int>> queue{{1, n - 1}};
      for (std::size_t h = 0; h < queue.size(); ++h) {
        const auto [lo, hi] = queue[h];
        if (lo > hi) continue;
        const int mid = (lo + hi) / 2;
        ws.q = q_a + (q_b - q_a) * (double(mid) / n);
        robot::updateKinematics(checker.model(), checker.robotPose(), ws);
        ++out.checks;
        if (!checker.collision().check(ws, &X, holding).free) {
          out.first_invalid = double(mid) / n;
          out.last_valid = 0;
          return out;
        }
        queue.push_back({lo, mid - 1});
        queue.push_back({mid + 1, hi});
      }
    }
    const auto c = checker.collision().certifyMotion(q_a, q_b, checker.robotPose(), &X, holding, params);
    out.checks += int(std::min<std::uint64_t>(c.result.states, 1u << 30));
    if (!c.free()) {
      out.first_invalid = c.result.s;
      out.last_valid = 0;
    }
    return out;
  };
}
/// The points of a tool line (joint vectors of one arm, IK-tracked at small steps)
/// that are kept when the line is written as straight joint segments: each dropped
/// point lies within `tol` (every joint) of the straight segment between the kept
/// points around it, at its share of the segment's length. Fewer points are fewer
/// corners where the timed robot must stop (docs/formats.md, "Timing"); what lies
/// between them is certified like any motion.
std::vector<std::size_t> thinLine(const std::vector<robot::ArmVector>& w, double tol, double max_span) {
  std::vector<std::size_t> keep{0};
  if (w.size() < 2) return keep;
  std::size_t a = 0;
  while (a + 1 < w.size()) {
    std::size_t b = a + 1;
    for (std::size_t c = a + 2; c < w.size(); ++c) {
      if ((w[c] - w[a]).cwiseAbs().maxCoeff() > max_span) break;  // points at least every max_span
      double total = 0;
      for (std::size_t k = a; k < c; ++k) total += (w[k + 1] - w[k]).norm();
      bool ok = total > 0;
      double along = 0;
      for (std::size_t k = a + 1; k < c && ok; ++k) {
        along += (w[k] - w[k - 1]).norm();
        const robot::ArmVector on = w[a] + (w[c] - w[a]) * (along / total);
        ok = (w[k] - on).cwiseAbs().maxCoeff() <= tol;
      }
      if (!ok) break;
      b = c;
    }
    keep.push_back(b);
    a = b;
  }
  return keep;
}

using Holders = std::vector<Holder>;

/// Accumulates plan points (full joint vector, object pose, holders) and segments.
class PlanBuilder {
 public:
  PlanBuilder(const grasps::GraspChecker& checker, double max_step) : checker_(checker), max_step_(max_step) {}

  const Eigen::VectorXd& q() const { return q_.back(); }
  const Configuration& object() const { return X_.back(); }
  int last() const { return int(q_.size()) - 1; }

  /// The last point's holders replaced (the point where a gripper has closed).
  void relabel(const Holders& holders) { holders_.back() = holders; }
  /// The hold whose switch the next points belong to.
  void setHold(int hold) { hold_ = hold; }
  const std::vector<int>& pointHolds() const { return point_hold_; }
  void push(const Eigen::VectorXd& q, const Configuration& X, const Holders& holders) {
    point_hold_.push_back(hold_);
    q_.push_back(q);
    X_.push_back(X);
    holders_.push_back(holders);
  }
  /// Moves the joints straight to `q`, a point at least every max_step of any
  /// joint (the validator's jump bound is larger), the object where it is.
  void moveTo(const Eigen::VectorXd& q, const Holders& holders) {
    const auto dense = arm_planning::densifyJointPath({q_.back(), q}, max_step_);
    for (std::size_t i = 1; i < dense.size(); ++i) push(dense[i], X_.back(), holders);
  }
  /// Drops the points after `first` and the segments that end after it (a stretch
  /// written again another way).
  void truncate(int first) {
    q_.resize(first + 1);
    X_.resize(first + 1);
    holders_.resize(first + 1);
    point_hold_.resize(first + 1);
    std::erase_if(segments_, [first](const plan::Segment& s) { return s.last > first; });
  }
  /// A segment from the point `first` to the last point so far (none if empty).
  void segment(SegmentLabel label, int arm, int first) {
    if (last() > first) segments_.push_back({label, checker_.model().arm(arm).name, first, last()});
  }

  /// Certifies the stretches from point `first` to the last point
  /// (robot::RobotCollisionChecker::certify; docs/collision.md), as the validator
  /// reads them: the object carried by an arm that holds at both ends of a stretch,
  /// at rest otherwise; the touch links of the carriers, and of `gripper_arm` (the
  /// arm closing onto or opening off the object on this segment, or -1), allowed on it.
  /// Returns what failed, or an empty string.
  std::string certify(int first, int gripper_arm, const collision::CertifyParams& params) const {
    if (last() <= first) return "";
    robot::RobotPath path;
    for (int i = first; i <= last(); ++i) {
      path.q.push_back(q_[i]);
      path.object.push_back(X_[i]);
    }
    for (int i = first; i < last(); ++i) {
      robot::HoldingArms holding;
      int carrier = -1;
      Configuration X_TO;
      for (const Holder& a : holders_[i])
        for (const Holder& b : holders_[i + 1])
          if (a.arm == b.arm && a.grasp == b.grasp) {
            holding = holding.with(a.arm);
            if (carrier < 0) {
              carrier = a.arm;
              X_TO = checker_.grasps().grasps[a.grasp].grasp_pose.inverse();
            }
          }
      if (gripper_arm >= 0) holding = holding.with(gripper_arm);
      path.holding.push_back(holding);
      path.carrier.push_back(carrier);
      path.X_TO.push_back(X_TO);
    }
    const auto c = checker_.collision().certify(path, checker_.robotPose(), params);
    return c.free() ? "" : c.pair.str();
  }

  plan::Plan build(const plan::TimingParams& timing) const {
    plan::Plan p;
    const plan::Timing t = plan::timeTrajectory(checker_.model(), q_, timing);
    for (std::size_t i = 0; i < q_.size(); ++i) {
      plan::PlanPoint pt;
      pt.positions = q_[i];
      pt.time_from_start = t.time[i];
      pt.velocities = t.velocity[i];
      pt.object = X_[i];
      Holders hs = holders_[i];
      std::sort(hs.begin(), hs.end(), [](const Holder& a, const Holder& b) { return a.arm < b.arm; });
      for (const Holder& h : hs)
        pt.holding.push_back({checker_.model().arm(h.arm).name, checker_.grasps().grasps[h.grasp].id});
      p.points.push_back(std::move(pt));
    }
    p.segments = segments_;
    return p;
  }

 private:
  const grasps::GraspChecker& checker_;
  double max_step_;
  std::vector<Eigen::VectorXd> q_;
  std::vector<Configuration> X_;
  std::vector<Holders> holders_;
  std::vector<plan::Segment> segments_;
  std::vector<int> point_hold_;
  int hold_ = 0;
};

}  // namespace

Extraction extractPlan(const GraspLayerModel& model, const std::vector<Hold>& holds, const ExtractionParams& params) {
  params.validate();
  REGRIP_CHECK(!holds.empty(), "no holds to extract");
  const grasps::GraspChecker& checker = model.checker();
  const robot::RobotModel& robot = checker.model();
  const auto& grasps = checker.grasps().grasps;
  Extraction out;
  grasps::GraspWorkspace gws(checker);
  robot::Workspace ws(robot);
  Rng rng(0x5EED);  // only tells a missing IK solution from a jump on a tool line

  // Collision of the whole robot at q with the object at X, `holders` touching it.
  auto validAt = [&](const Configuration& X, robot::HoldingArms holders) {
    return [&, X, holders](const Eigen::VectorXd& q) {
      ws.q = q;
      robot::updateKinematics(robot, checker.robotPose(), ws);
      return checker.collision().check(ws, &X, holders).free;
    };
  };
  // The joint vector q with one arm's gripper, or chain joints, changed.
  auto withGripper = [&](Eigen::VectorXd q, int arm, double opening) {
    robot::setGripperOpening(robot, arm, opening, q);
    return q;
  };
  auto withArm = [&](Eigen::VectorXd q, int arm, const ArmVector& qa) {
    robot::setArm(robot, arm, qa, q);
    return q;
  };
  auto armOf = [&](const Eigen::VectorXd& q, int arm) { return robot::getArm(robot, arm, q); };
  auto fail = [&](int i, const std::string& why) {
    out.failure = ExtractionFailure{i, holds[i].arm, holds[i].grasp, holds[i].from, why};
    return out;
  };

  PlanBuilder b(checker, params.max_joint_step);
  b.push(checker.homeVariables(), model.at(0.0), {});
  // Every motion written is certified before the next is planned (docs/collision.md):
  // a stretch that is not is a failed switch, which the search treats as a dead end.
  auto certified = [&](int first, int gripper_arm) { return b.certify(first, gripper_arm, params.certify); };
  auto plan = [&](int arm, const robot::ArmVector& goal, const Configuration& X, robot::HoldingArms holding) {
    return arm_planning::planArmMotion(robot, arm, b.q(), goal, validAt(X, holding), params.arm, nullptr,
                                       certifiedMotion(checker, X, holding, params.certify));
  };

  // A line of arm joints (an IK-tracked tool line, a carry) written through its
  // thinned points (thinLine) by `write(k)`, which appends line point k, and
  // certified; where the thinned line is not certified free, through all of its
  // points instead. Returns what the written line hits ("" when free).
  auto writeThinned = [&](const std::vector<robot::ArmVector>& line, int arm, SegmentLabel label,
                          const std::function<void(std::size_t)>& write) {
    const int first = b.last();
    const bool may_thin = params.tool_line_tolerance > 0;
    std::string hit;
    for (const bool thin : {may_thin, false}) {
      std::vector<std::size_t> keep;
      if (thin) {
        keep = thinLine(line, params.tool_line_tolerance, params.max_joint_step);
      } else {
        for (std::size_t k = 0; k < line.size(); ++k) keep.push_back(k);
      }
      for (std::size_t k = 1; k < keep.size(); ++k) write(keep[k]);
      b.segment(label, arm, first);
      hit = certified(first, -1);
      if (hit.empty() || !thin) break;
      b.truncate(first);
    }
    return hit;
  };
  // A tool line: straight joint moves between its points, the object where it is.
  auto writeLine = [&](const std::vector<robot::ArmVector>& line, int arm, const Holders& holders,
                       SegmentLabel label) {
    return writeThinned(line, arm, label, [&](std::size_t k) { b.moveTo(withArm(b.q(), arm, line[k]), holders); });
  };

  // Holding, as the validator reads it (docs/formats.md, "Plan validation"): an arm
  // holds from the point its gripper has closed to the grasp's opening until the
  // point before it starts to open; the closing and opening themselves are motions
  // of a gripper alone, on which its fingers may meet the object.
  for (std::size_t i = 0; i < holds.size(); ++i) {
    b.setHold(int(i));
    const Hold& h = holds[i];
    const Configuration X = model.at(h.from);
    const int prev = i > 0 ? holds[i - 1].arm : -1;
    const Holders before = prev >= 0 ? Holders{{prev, holds[i - 1].grasp}} : Holders{};
    Holders both = before;
    both.push_back({h.arm, h.grasp});
    const Holders after{{h.arm, h.grasp}};
    const robot::HoldingArms held = prev >= 0 ? robot::HoldingArms::of(prev) : robot::HoldingArms::none();
    const auto& g = grasps[h.grasp];

    // The approach line, with the rest of the robot as it is now.
    grasps::RobotContext ctx;
    ctx.q = b.q();
    ctx.holding = held;
    const auto approach =
        grasps::followToolLine(checker, gws, h.arm, h.grasp, X, h.q_from, grasps::ToolLine::kApproach, rng, ctx);
    if (!approach.acceptable() || approach.waypoints.empty()) return fail(int(i), "approach line blocked");

    // Transit: open to the pre-grasp opening (in place), then the arm to its pre-grasp.
    int first = b.last();
    b.moveTo(withGripper(b.q(), h.arm, g.pre_grasp_opening), before);
    const auto motion = plan(h.arm, approach.waypoints.front(), X, held);
    if (!motion.solved())
      return fail(int(i), std::string("transit to the pre-grasp: ") + arm_planning::toString(motion.status));
    if (motion.method == arm_planning::ArmMotionMethod::kPlanned) ++out.transits_planned;
    for (std::size_t k = 1; k < motion.waypoints.size(); ++k) b.moveTo(motion.waypoints[k], before);
    b.segment(SegmentLabel::kTransit, h.arm, first);
    if (const auto hit = certified(first, -1); !hit.empty()) return fail(int(i), "transit not certified: " + hit);

    // Approach: straight to the grasp pose, the gripper open.
    {
      std::vector<robot::ArmVector> line(approach.waypoints.begin(), approach.waypoints.end() - 1);
      line.push_back(h.q_from);  // the line ends exactly at the searched joints
      if (const auto hit = writeLine(line, h.arm, before, SegmentLabel::kApproach); !hit.empty())
        return fail(int(i), "approach not certified: " + hit);
    }

    // Close on the object (with the previous holder: a hand-off, both hold once closed).
    first = b.last();
    b.moveTo(withGripper(b.q(), h.arm, g.opening), before);
    b.relabel(both);
    b.segment(prev >= 0 ? SegmentLabel::kHandoff : SegmentLabel::kGrasp, h.arm, first);
    if (const auto hit = certified(first, h.arm); !hit.empty()) return fail(int(i), "closing not certified: " + hit);

    if (prev >= 0) {
      // The previous holder opens, retreats and, if it would block the transfer, parks.
      const Hold& ph = holds[i - 1];
      first = b.last();
      b.moveTo(withGripper(b.q(), prev, grasps[ph.grasp].pre_grasp_opening), after);
      b.segment(SegmentLabel::kRelease, prev, first);
      if (const auto hit = certified(first, prev); !hit.empty()) return fail(int(i), "opening not certified: " + hit);
      grasps::RobotContext afterCtx;
      afterCtx.q = b.q();
      afterCtx.holding = robot::HoldingArms::of(h.arm);
      const auto retreat = grasps::followToolLine(checker, gws, prev, ph.grasp, X, armOf(b.q(), prev),
                                                  grasps::ToolLine::kRetreat, rng, afterCtx);
      if (!retreat.acceptable()) return fail(int(i), "retreat line of the releasing arm blocked");
      if (const auto hit = writeLine(retreat.waypoints, prev, after, SegmentLabel::kRetreat); !hit.empty())
        return fail(int(i), "retreat not certified: " + hit);
      // The search followed this hold with the other arm at home. Where the released
      // arm stands now is checked against every state of the transfer; if it is in
      // the way, it parks at home.
      bool blocks = false;
      for (std::size_t k = 1; k < h.track.s.size() && !blocks; ++k)
        blocks = !validAt(model.at(h.track.s[k]), robot::HoldingArms::of(h.arm))(withArm(b.q(), h.arm, h.track.q[k]));
      if (blocks) {
        const auto park = plan(prev, robot.arm(prev).home, X, robot::HoldingArms::of(h.arm));
        if (!park.solved())
          return fail(int(i), std::string("park of the releasing arm: ") + arm_planning::toString(park.status));
        first = b.last();
        for (std::size_t k = 1; k < park.waypoints.size(); ++k) b.moveTo(park.waypoints[k], after);
        b.segment(SegmentLabel::kPark, prev, first);
        if (const auto hit = certified(first, -1); !hit.empty()) return fail(int(i), "park not certified: " + hit);
        ++out.parks;
      }
    }

    // Transfer: the holder carries the object along the path with the searched joints.
    // Thinned as the tool lines are: the object at each point kept where the search
    // put it; between points it rides on the certified joint segment.
    const std::string transfer_hit = writeThinned(h.track.q, h.arm, SegmentLabel::kTransfer, [&](std::size_t k) {
      b.push(withArm(b.q(), h.arm, h.track.q[k]), model.at(h.track.s[k]), after);
    });
    if (!transfer_hit.empty()) return fail(int(i), "transfer not certified: " + transfer_hit);
  }

  // At the goal: the last holder opens, retreats along its retreat line, and parks.
  {
    const int last_hold = int(holds.size()) - 1;
    const Hold& h = holds.back();
    const Configuration X = b.object();
    int first = b.last();
    b.moveTo(withGripper(b.q(), h.arm, grasps[h.grasp].pre_grasp_opening), {});
    b.segment(SegmentLabel::kRelease, h.arm, first);
    if (const auto hit = certified(first, h.arm); !hit.empty()) return fail(last_hold, "opening not certified: " + hit);
    grasps::RobotContext ctx;
    ctx.q = b.q();
    const auto retreat = grasps::followToolLine(checker, gws, h.arm, h.grasp, X, armOf(b.q(), h.arm),
                                                grasps::ToolLine::kRetreat, rng, ctx);
    if (!retreat.acceptable()) {
      // The straight retreat is blocked (an obstacle beside the goal): the open
      // gripper leaves by a planned motion home instead; nothing holds any more.
      const auto away = plan(h.arm, robot.arm(h.arm).home, X, robot::HoldingArms::none());
      if (!away.solved())
        return fail(last_hold, std::string("leaving the object at the goal: the retreat line is blocked and ") +
                                   "no arm motion home was found (" + arm_planning::toString(away.status) +
                                   "; retreat: " + grasps::toString(retreat.status) + " " + retreat.hit.str() + ")");
      if (away.method == arm_planning::ArmMotionMethod::kPlanned) ++out.transits_planned;
      first = b.last();
      for (std::size_t k = 1; k < away.waypoints.size(); ++k) b.moveTo(away.waypoints[k], {});
      b.segment(SegmentLabel::kPark, h.arm, first);
      if (const auto hit = certified(first, -1); !hit.empty()) return fail(last_hold, "park not certified: " + hit);
    } else {
      if (const auto hit = writeLine(retreat.waypoints, h.arm, {}, SegmentLabel::kRetreat); !hit.empty())
        return fail(last_hold, "retreat not certified: " + hit);
      const auto park = plan(h.arm, robot.arm(h.arm).home, X, robot::HoldingArms::none());
      if (park.solved()) {
        first = b.last();
        for (std::size_t k = 1; k < park.waypoints.size(); ++k) b.moveTo(park.waypoints[k], {});
        b.segment(SegmentLabel::kPark, h.arm, first);
        if (const auto hit = certified(first, -1); !hit.empty()) return fail(last_hold, "park not certified: " + hit);
      }
    }
  }

  out.plan = b.build(params.timing);
  out.point_hold = b.pointHolds();
  out.ok = true;
  return out;
}

}  // namespace regrip::manipulation
