#include "regrip/manipulation/extraction.hpp"

#include <algorithm>
#include <cmath>

#include "regrip/arm_planning/joint_motion.hpp"
#include "regrip/core/error.hpp"

namespace regrip::manipulation {

void ExtractionParams::validate() const {
  arm.validate();
  timing.validate();
  if (!(max_joint_step > 0) || !std::isfinite(max_joint_step))
    throw InputError("", "max_joint_step", "must be a positive number");
}

namespace {

using plan::SegmentLabel;

/// An arm on the object with one of its grasps.
struct Holder {
  int arm, grasp;
};
using Holders = std::vector<Holder>;

/// Accumulates plan points (full joint vector, object pose, holders) and segments.
class PlanBuilder {
 public:
  PlanBuilder(const grasps::GraspChecker& checker, double max_step) : checker_(checker), max_step_(max_step) {}

  const Eigen::VectorXd& q() const { return q_.back(); }
  const Configuration& object() const { return X_.back(); }
  int last() const { return int(q_.size()) - 1; }

  void push(const Eigen::VectorXd& q, const Configuration& X, const Holders& holders) {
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
  /// A segment from the point `first` to the last point so far (none if empty).
  void segment(SegmentLabel label, int arm, int first) {
    if (last() > first) segments_.push_back({label, checker_.model().arm(arm).name, first, last()});
  }

  plan::Plan build(const plan::TimingParams& timing) const {
    plan::Plan p;
    const auto t = plan::timeStamps(checker_.model(), q_, timing);
    for (std::size_t i = 0; i < q_.size(); ++i) {
      plan::PlanPoint pt;
      pt.positions = q_[i];
      pt.time_from_start = t[i];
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

  // Holding, as the validator reads it (docs/formats.md, "Plan validation"): an
  // arm holds from the point its tool reaches the grasp pose (gripper still open)
  // until it opens there again, so closing and opening happen while it holds and
  // only then may its fingers touch the object.
  for (std::size_t i = 0; i < holds.size(); ++i) {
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
    const auto motion =
        arm_planning::planArmMotion(robot, h.arm, b.q(), approach.waypoints.front(), validAt(X, held), params.arm);
    if (!motion.solved())
      return fail(int(i), std::string("transit to the pre-grasp: ") + arm_planning::toString(motion.status));
    if (motion.method == arm_planning::ArmMotionMethod::kPlanned) ++out.transits_planned;
    for (std::size_t k = 1; k < motion.waypoints.size(); ++k) b.moveTo(motion.waypoints[k], before);
    b.segment(SegmentLabel::kTransit, h.arm, first);

    // Approach: straight to the grasp pose; holding from the grasp pose on.
    first = b.last();
    for (std::size_t k = 1; k + 1 < approach.waypoints.size(); ++k)
      b.moveTo(withArm(b.q(), h.arm, approach.waypoints[k]), before);
    b.push(withArm(b.q(), h.arm, h.q_from), X, both);
    b.segment(SegmentLabel::kApproach, h.arm, first);

    // Close on the object (with the previous holder: a hand-off, both hold).
    first = b.last();
    b.moveTo(withGripper(b.q(), h.arm, g.opening), both);
    b.segment(prev >= 0 ? SegmentLabel::kHandoff : SegmentLabel::kGrasp, h.arm, first);

    if (prev >= 0) {
      // The previous holder opens, retreats and, if it would block the transfer, parks.
      const Hold& ph = holds[i - 1];
      first = b.last();
      b.moveTo(withGripper(b.q(), prev, grasps[ph.grasp].pre_grasp_opening), both);
      b.segment(SegmentLabel::kRelease, prev, first);
      grasps::RobotContext afterCtx;
      afterCtx.q = b.q();
      afterCtx.holding = robot::HoldingArms::of(h.arm);
      const auto retreat = grasps::followToolLine(checker, gws, prev, ph.grasp, X, armOf(b.q(), prev),
                                                  grasps::ToolLine::kRetreat, rng, afterCtx);
      if (!retreat.acceptable()) return fail(int(i), "retreat line of the releasing arm blocked");
      first = b.last();
      for (std::size_t k = 1; k < retreat.waypoints.size(); ++k)
        b.moveTo(withArm(b.q(), prev, retreat.waypoints[k]), after);
      b.segment(SegmentLabel::kRetreat, prev, first);
      // The search followed this hold with the other arm at home. Where the released
      // arm stands now is checked against every state of the transfer; if it is in
      // the way, it parks at home.
      bool blocks = false;
      for (std::size_t k = 1; k < h.track.s.size() && !blocks; ++k)
        blocks = !validAt(model.at(h.track.s[k]), robot::HoldingArms::of(h.arm))(withArm(b.q(), h.arm, h.track.q[k]));
      if (blocks) {
        const auto park = arm_planning::planArmMotion(robot, prev, b.q(), robot.arm(prev).home,
                                                      validAt(X, robot::HoldingArms::of(h.arm)), params.arm);
        if (!park.solved())
          return fail(int(i), std::string("park of the releasing arm: ") + arm_planning::toString(park.status));
        first = b.last();
        for (std::size_t k = 1; k < park.waypoints.size(); ++k) b.moveTo(park.waypoints[k], after);
        b.segment(SegmentLabel::kPark, prev, first);
        ++out.parks;
      }
    }

    // Transfer: the holder carries the object along the path with the searched joints.
    first = b.last();
    for (std::size_t k = 1; k < h.track.s.size(); ++k)
      b.push(withArm(b.q(), h.arm, h.track.q[k]), model.at(h.track.s[k]), after);
    b.segment(SegmentLabel::kTransfer, h.arm, first);
  }

  // At the goal: the last holder opens, retreats along its retreat line, and parks.
  {
    const Hold& h = holds.back();
    const Configuration X = b.object();
    const Holders last{{h.arm, h.grasp}};
    int first = b.last();
    b.moveTo(withGripper(b.q(), h.arm, grasps[h.grasp].pre_grasp_opening), last);
    b.segment(SegmentLabel::kRelease, h.arm, first);
    grasps::RobotContext ctx;
    ctx.q = b.q();
    const auto retreat = grasps::followToolLine(checker, gws, h.arm, h.grasp, X, armOf(b.q(), h.arm),
                                                grasps::ToolLine::kRetreat, rng, ctx);
    if (!retreat.acceptable()) {
      // The straight retreat is blocked (an obstacle beside the goal): the open
      // gripper leaves by a planned motion home instead; nothing holds any more.
      const auto away = arm_planning::planArmMotion(robot, h.arm, b.q(), robot.arm(h.arm).home,
                                                    validAt(X, robot::HoldingArms::none()), params.arm);
      if (!away.solved())
        return fail(int(holds.size()) - 1,
                    std::string("leaving the object at the goal: the retreat line is blocked and ") +
                        "no arm motion home was found (" + arm_planning::toString(away.status) +
                        "; retreat: " + grasps::toString(retreat.status) + " " + retreat.hit.str() + ")");
      if (away.method == arm_planning::ArmMotionMethod::kPlanned) ++out.transits_planned;
      first = b.last();
      for (std::size_t k = 1; k < away.waypoints.size(); ++k) b.moveTo(away.waypoints[k], {});
      b.segment(SegmentLabel::kPark, h.arm, first);
    } else {
      first = b.last();
      for (std::size_t k = 1; k < retreat.waypoints.size(); ++k)
        b.moveTo(withArm(b.q(), h.arm, retreat.waypoints[k]), {});
      b.segment(SegmentLabel::kRetreat, h.arm, first);
      const auto park = arm_planning::planArmMotion(robot, h.arm, b.q(), robot.arm(h.arm).home,
                                                    validAt(X, robot::HoldingArms::none()), params.arm);
      if (park.solved()) {
        first = b.last();
        for (std::size_t k = 1; k < park.waypoints.size(); ++k) b.moveTo(park.waypoints[k], {});
        b.segment(SegmentLabel::kPark, h.arm, first);
      }
    }
  }

  out.plan = b.build(params.timing);
  out.ok = true;
  return out;
}

}  // namespace regrip::manipulation
