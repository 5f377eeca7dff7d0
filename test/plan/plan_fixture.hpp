#pragma once
// A valid two-arm plan built by hand, without any search (test/data/plan_box): the
// left arm takes the box from its stand from the side, carries it to the middle,
// the right arm takes it from above while the left still holds it, the left lets go
// and parks, the right carries it to the goal and lets go. Arm motions are straight
// lines in joint space (transits) or tool poses tracked with the robot layer's IK
// (approach, carry, retreat); the object is tool pose * grasp^-1 at every held point.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "regrip/core/interpolation.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/manipulation/plan_identity.hpp"
#include "regrip/plan/identity.hpp"
#include "regrip/plan/plan.hpp"
#include "regrip/plan/validate.hpp"
#include "regrip/robot/ik.hpp"
#include "regrip/robot/workspace.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::plan::test {

inline std::filesystem::path puzzleDir() { return std::filesystem::path(REGRIP_TEST_DATA) / "plan_box"; }

struct Setup {
  scene::Puzzle pz;
  grasps::PuzzleRobot pr;
  collision::CollisionWorld world;
  ValidationInputs in;
  explicit Setup(scene::Puzzle p)
      : pz(std::move(p)),
        pr(grasps::loadPuzzleRobot(pz)),
        world(pz.worldFor(pz.problems.get("carry"))),
        in(manipulation::validationInputs(pz, pz.problems.get("carry"), pr, world)) {}
  static const Setup& get() {
    static const std::unique_ptr<Setup> s = std::make_unique<Setup>(scene::loadPuzzle(puzzleDir()));
    return *s;
  }
};

/// Appends points to a plan: the robot's joints, the object, who holds it.
class PlanBuilder {
 public:
  /// `strict`: every IK solve must succeed (the valid plan); corrupted variants
  /// only need to reach their fault.
  PlanBuilder(const Setup& s, bool strict) : s_(s), m_(*s.pr.model), ws_(m_), strict_(strict) {
    q_ = m_.defaultVariables();  // arms at home, fingers closed
    object_ = s.in.start;
    push();
  }

  int arm(const std::string& name) const { return m_.armIndex(name); }
  Configuration tool(int arm) {
    ws_.q = q_;
    robot::updateKinematics(m_, s_.pr.X_WR, ws_);
    return ws_.X_WL[m_.arm(arm).tip_link].configuration();
  }
  robot::ArmVector armJoints(int arm) {
    ws_.q = q_;
    return robot::getArm(m_, arm, ws_);
  }
  const Configuration& graspPose(const std::string& id) const { return s_.in.grasps.at(id); }

  /// Cold IK for a tool pose in the world, seeded at the arm's current joints.
  robot::ArmVector ik(int arm, const Configuration& X_WT) {
    tool(arm);
    const Configuration X_WB = ws_.X_WL[m_.arm(arm).base_link].configuration();
    Rng rng(7);
    const auto r = robot::solveIk(m_.arm(arm).chain, X_WB.inverse() * X_WT, robot::getArm(m_, arm, ws_), rng);
    if (strict_) {
      EXPECT_TRUE(r.solved()) << "no IK for arm " << m_.arm(arm).name << " at " << X_WT.str();
    }
    return r.q;
  }

  /// A straight joint-space motion of one arm, a point every `step` rad at most.
  void jointMove(SegmentLabel label, int arm, const robot::ArmVector& target, double step = 0.05) {
    const int first = last();
    ws_.q = q_;
    const robot::ArmVector from = robot::getArm(m_, arm, ws_);
    const int n = std::max(1, int(std::ceil((target - from).cwiseAbs().maxCoeff() / step)));
    for (int k = 1; k <= n; ++k) {
      ws_.q = q_;
      robot::setArm(m_, arm, from + (target - from) * (double(k) / n), ws_);
      q_ = ws_.q;
      follow();
      push();
    }
    segments_.push_back({label, m_.arm(arm).name, first, last()});
  }

  /// The tool moved along a straight line (position linear, orientation slerp) to
  /// X_WT, tracked with IK at steps of at most `step` [m].
  void toolMove(SegmentLabel label, int arm, const Configuration& X_WT, double step = 0.002) {
    const int first = last();
    const Configuration from = tool(arm);
    const int n = std::max(1, int(std::ceil((X_WT.p - from.p).norm() / step)));
    for (int k = 1; k <= n; ++k) {
      tool(arm);
      const Configuration X_WB = ws_.X_WL[m_.arm(arm).base_link].configuration();
      const auto r = robot::trackIk(m_.arm(arm).chain, X_WB.inverse() * interpolate(from, X_WT, double(k) / n),
                                    robot::getArm(m_, arm, ws_));
      if (strict_) {
        EXPECT_TRUE(r.solved()) << "tracking IK failed at step " << k << " of " << n;
      }
      ws_.q = q_;
      robot::setArm(m_, arm, r.q, ws_);
      q_ = ws_.q;
      follow();
      push();
    }
    segments_.push_back({label, m_.arm(arm).name, first, last()});
  }

  /// Opens or closes a gripper in `steps` points; `hold`: the last point holds the
  /// object with this grasp; `release`: the first point no longer holds it.
  void gripper(SegmentLabel label, int arm, double opening, const std::string& hold = "", bool release = false,
               int steps = 4) {
    const int first = last();
    const robot::Arm& a = m_.arm(arm);
    const double from = q_[a.gripper_variable], to = opening * a.joint_per_opening;
    if (release) std::erase_if(holding_, [&](const Hold& h) { return h.arm == a.name; });
    for (int k = 1; k <= steps; ++k) {
      q_[a.gripper_variable] = from + (to - from) * double(k) / steps;
      if (k == steps && !hold.empty()) {
        holding_.push_back({a.name, hold});
        std::sort(holding_.begin(), holding_.end(),
                  [&](const Hold& x, const Hold& y) { return m_.armIndex(x.arm) < m_.armIndex(y.arm); });
      }
      push();
    }
    segments_.push_back({label, a.name, first, last()});
  }

  void segment(SegmentLabel label, const std::string& arm, int first, int last) {
    segments_.push_back({label, arm, first, last});
  }
  int last() const { return int(qs_.size()) - 1; }
  const Configuration& object() const { return object_; }

  Plan build(const TimingParams& timing = {}) const {
    Plan p;
    p.joint_names = jointNames(m_);
    const Timing t = timeTrajectory(m_, qs_, timing);
    for (std::size_t i = 0; i < qs_.size(); ++i)
      p.points.push_back({qs_[i], t.time[i], t.velocity[i], objects_[i], holds_[i]});
    setPlanIdentity(p, s_.in.identity);  // after the points: it lists the grasps they hold
    p.segments = segments_;
    p.summary.grasp_switches = 2;
    return p;
  }

 private:
  // While held, the object goes where the first holder's tool takes it.
  void follow() {
    if (holding_.empty()) return;
    const int a = m_.armIndex(holding_.front().arm);
    object_ = tool(a) * graspPose(holding_.front().grasp).inverse();
  }
  void push() {
    qs_.push_back(q_);
    objects_.push_back(object_);
    holds_.push_back(holding_);
  }

  const Setup& s_;
  const robot::RobotModel& m_;
  robot::Workspace ws_;
  Eigen::VectorXd q_;
  Configuration object_;
  std::vector<Hold> holding_;
  std::vector<Eigen::VectorXd> qs_;
  std::vector<Configuration> objects_;
  std::vector<std::vector<Hold>> holds_;
  std::vector<Segment> segments_;
  bool strict_;
};

struct BuildOptions {
  double approach_drop = 0;  ///< [m]: the left gripper's approach lowered by this much (into the stand)
  double right_drop = 0;     ///< [m]: the right gripper's approach lowered by this much (onto the box)
  /// [m]: the right gripper's grasp moved this far along the left tool's approach axis,
  /// away from the left palm (whose side face the right palm's is flush with otherwise).
  double right_away = 0;
  bool swing_out = true;  ///< the left arm swings out before parking (else it sweeps into the right palm)
  double left_close = 0.03;  ///< [m]: the opening the left gripper closes to on the box (the grasp's: 0.03)
  bool strict = true;     ///< fail the test on any IK failure
};

/// The hand-off plan described at the top of this file.
inline Plan buildHandoffPlan(const BuildOptions& o = {}) {
  const Setup& s = Setup::get();
  PlanBuilder b(s, o.strict);
  const int L = b.arm("left"), R = b.arm("right");
  using SL = SegmentLabel;
  const Eigen::Vector3d down(0, 0, -o.approach_drop);
  auto pre = [](const Configuration& X_WT, double d) {  // back along the tool's x (approach direction)
    return Configuration(X_WT.p - X_WT.q * Eigen::Vector3d(d, 0, 0), X_WT.q);
  };
  // Left: open, transit to the pre-grasp, approach, close on the box.
  const Configuration X_grasp_L = s.in.start * b.graspPose("side");
  const Configuration X_grasp_L_low(X_grasp_L.p + down, X_grasp_L.q);
  b.gripper(SL::kTransit, L, 0.06);
  b.jointMove(SL::kTransit, L, b.ik(L, pre(X_grasp_L_low, 0.08)));
  b.toolMove(SL::kApproach, L, X_grasp_L_low);
  b.gripper(SL::kGrasp, L, o.left_close, "side");
  // Carry to the middle, lifting 5 cm.
  const Configuration H(Eigen::Vector3d(0.55, 0.0, 0.85), Eigen::Quaterniond::Identity());
  b.toolMove(SL::kTransfer, L, H * b.graspPose("side"));
  // Right: open, transit above, approach down, close: both hold.
  const int handoff_first = b.last();
  Configuration X_grasp_R = b.object() * b.graspPose("top");
  // The transit ends at the valid plan's pre-grasp whatever the drop: only the
  // straight approach goes lower. (A joint-space transit to a lower pre-grasp
  // sweeps the arm elsewhere, into whatever its IK solution passes.)
  const Configuration X_pre_R = pre(X_grasp_R, 0.08);
  X_grasp_R.p.z() -= o.right_drop;
  X_grasp_R.p += o.right_away * ((b.object() * b.graspPose("side")).q * Eigen::Vector3d::UnitX());
  b.gripper(SL::kTransit, R, 0.06);
  b.jointMove(SL::kTransit, R, b.ik(R, X_pre_R));
  b.toolMove(SL::kApproach, R, X_grasp_R);
  b.gripper(SL::kGrasp, R, 0.03, "top");
  // Left lets go, retreats and parks.
  b.gripper(SL::kRelease, L, 0.06, "", true);
  b.segment(SL::kHandoff, "right", handoff_first, b.last());
  b.toolMove(SL::kRetreat, L, pre(b.tool(L), 0.08));
  // Swing out to the left (shoulder pan to its home value) before the rest of the
  // joint-space park, which would otherwise sweep the fingers up into the right palm.
  robot::ArmVector q_out = b.armJoints(L);
  q_out[0] = Setup::get().pr.model->arm(L).home[0];
  if (o.swing_out) b.jointMove(SL::kPark, L, q_out);
  b.jointMove(SL::kPark, L, Setup::get().pr.model->arm(L).home);
  // Right carries to the goal, lets go, retreats up and parks.
  b.toolMove(SL::kTransfer, R, s.in.goal * b.graspPose("top"));
  b.gripper(SL::kRelease, R, 0.06, "", true);
  b.toolMove(SL::kRetreat, R, pre(b.tool(R), 0.08));
  b.jointMove(SL::kPark, R, Setup::get().pr.model->arm(R).home);
  return b.build();
}

/// Index of the first point where `pred` holds.
template <typename Pred>
int firstPoint(const Plan& p, Pred pred) {
  for (std::size_t i = 0; i < p.points.size(); ++i)
    if (pred(p.points[i])) return int(i);
  return -1;
}

}  // namespace regrip::plan::test
