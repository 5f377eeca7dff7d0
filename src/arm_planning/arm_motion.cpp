#include "regrip/arm_planning/arm_motion.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "regrip/core/error.hpp"

namespace regrip::arm_planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

void ArmMotionParams::validate() const {
  const auto& names = armPlannerNames();
  if (std::find(names.begin(), names.end(), planner) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError("", "planner", "unknown planner '" + planner + "' (one of " + list + ")");
  }
  auto positive = [](double v, const char* field) {
    if (!(v > 0) || !std::isfinite(v)) throw InputError("", field, "must be a positive number");
  };
  positive(time_budget_s, "time_budget_s");
  positive(resolution, "resolution");
  positive(simplify_time_s, "simplify_time_s");
  if (check_budget == 0) throw InputError("", "check_budget", "must be at least 1");
}

const std::vector<std::string>& armPlannerNames() {
  static const std::vector<std::string> names{"RRTConnect", "RRT", "BiTRRT", "PRM", "KPIECE1"};
  return names;
}

const char* toString(ArmMotionStatus s) {
  switch (s) {
    case ArmMotionStatus::kSolved:
      return "solved";
    case ArmMotionStatus::kStartInvalid:
      return "start invalid";
    case ArmMotionStatus::kGoalInvalid:
      return "goal invalid";
    case ArmMotionStatus::kNoPath:
      return "no path";
    case ArmMotionStatus::kTimeout:
      return "timeout";
    case ArmMotionStatus::kCancelled:
      return "cancelled";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

/// The planner by name. Private on purpose: it becomes ompl_support's factory
/// (docs/architecture.md, "Layers") once that layer exists.
ob::PlannerPtr makePlanner(const ob::SpaceInformationPtr& si, const std::string& name) {
  if (name == "RRTConnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "RRT") return std::make_shared<og::RRT>(si);
  if (name == "BiTRRT") return std::make_shared<og::BiTRRT>(si);
  if (name == "PRM") return std::make_shared<og::PRM>(si);
  if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(si);
  REGRIP_CHECK(false, "unknown planner " + name);
  return nullptr;
}

/// One planning call's view of the arm: OMPL state <-> full robot joint vector, the
/// counted validity, the budgets.
class ArmProblem {
 public:
  ArmProblem(const robot::RobotModel& model, int arm, const Eigen::VectorXd& q_start,
             const RobotStateValidity& validity, const ArmMotionParams& params, const std::atomic<bool>* cancel,
             const RobotMotionCheck& motion)
      : model_(model),
        arm_(arm),
        variables_(model.arm(arm).variables),
        q_start_(q_start),
        validity_(validity),
        params_(params),
        cancel_(cancel),
        motion_(motion),
        t0_(Clock::now()) {
    counted_ = [this](const Eigen::VectorXd& q) {
      checks_.fetch_add(1, std::memory_order_relaxed);
      return validity_(q);
    };
  }

  const robot::RobotModel& model() const { return model_; }
  int arm() const { return arm_; }
  const ArmMotionParams& params() const { return params_; }
  const RobotStateValidity& validity() const { return counted_; }
  /// The straight motion q_a -> q_b: the caller's certified check when given, else
  /// states at params.resolution.
  JointMotionCheck motion(const Eigen::VectorXd& q_a, const Eigen::VectorXd& q_b) const {
    if (!motion_) return checkJointMotion(model_, arm_, q_a, q_b, counted_, params_.resolution);
    JointMotionCheck c = motion_(q_a, q_b);
    checks_.fetch_add(std::uint64_t(std::max(c.checks, 1)), std::memory_order_relaxed);
    return c;
  }
  std::uint64_t checks() const { return checks_.load(std::memory_order_relaxed); }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }
  bool timedOut() const { return elapsed() >= params_.time_budget_s; }
  bool budgetSpent() const { return checks() >= params_.check_budget; }

  /// The start with the arm's joints set from an arm vector / an OMPL state.
  Eigen::VectorXd robotVector(const robot::ArmVector& q_arm) const {
    Eigen::VectorXd q = q_start_;
    for (std::size_t i = 0; i < variables_.size(); ++i) q[variables_[i]] = q_arm[int(i)];
    return q;
  }
  Eigen::VectorXd robotVector(const ob::State* s) const {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    Eigen::VectorXd q = q_start_;
    for (std::size_t i = 0; i < variables_.size(); ++i) q[variables_[i]] = v[i];
    return q;
  }
  void toState(const Eigen::VectorXd& q, ob::State* s) const {
    double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t i = 0; i < variables_.size(); ++i) v[i] = q[variables_[i]];
  }

 private:
  const robot::RobotModel& model_;
  int arm_;
  const std::vector<int>& variables_;
  const Eigen::VectorXd& q_start_;
  const RobotStateValidity& validity_;
  RobotStateValidity counted_;
  const ArmMotionParams& params_;
  const std::atomic<bool>* cancel_;
  const RobotMotionCheck& motion_;
  Clock::time_point t0_;
  // Atomic although validity runs on this thread: OMPL's PRM evaluates the
  // termination condition (which reads it) on its solution-checking thread.
  mutable std::atomic<std::uint64_t> checks_{0};
};

/// OMPL's motion check is our straight segment check, so the planner, the
/// shortcutting and the re-validation agree on what a valid motion is, at exactly
/// params.resolution per joint (not OMPL's fraction of the space's extent).
class ArmMotionValidator : public ob::MotionValidator {
 public:
  ArmMotionValidator(ob::SpaceInformation* si, const ArmProblem& problem)
      : ob::MotionValidator(si), problem_(problem) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const JointMotionCheck c = check(s1, s2);
    count(c.valid());
    return c.valid();
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const JointMotionCheck c = check(s1, s2);
    if (!c.valid()) {
      if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, c.last_valid, last_valid.first);
      last_valid.second = c.last_valid;
    }
    count(c.valid());
    return c.valid();
  }

 private:
  JointMotionCheck check(const ob::State* s1, const ob::State* s2) const {
    return problem_.motion(problem_.robotVector(s1), problem_.robotVector(s2));
  }
  void count(bool valid) const {
    if (valid)
      ++valid_;
    else
      ++invalid_;
  }
  const ArmProblem& problem_;
};

/// Continuous joints get half a turn of room beyond the start and the goal
/// (arm_motion.hpp): enough for any motion between them, and no wrap-around. The
/// other bounds are the limits widened to the start and the goal, which
/// KinematicChain::withinLimits accepts up to a tolerance that OMPL's bounds check
/// does not have.
ob::RealVectorBounds armBounds(const robot::KinematicChain& chain, const robot::ArmVector& q_start,
                               const robot::ArmVector& q_goal) {
  ob::RealVectorBounds bounds(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    if (chain.joint(i).continuous || !std::isfinite(chain.lower()[i]) || !std::isfinite(chain.upper()[i])) {
      bounds.setLow(i, std::min(q_start[i], q_goal[i]) - std::numbers::pi);
      bounds.setHigh(i, std::max(q_start[i], q_goal[i]) + std::numbers::pi);
    } else {
      bounds.setLow(i, std::min({chain.lower()[i], q_start[i], q_goal[i]}));
      bounds.setHigh(i, std::max({chain.upper()[i], q_start[i], q_goal[i]}));
    }
  }
  return bounds;
}

/// Every consecutive pair a valid straight motion at the resolution.
bool pathValid(const ArmProblem& problem, const std::vector<Eigen::VectorXd>& path) {
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    if (!problem.motion(path[k], path[k + 1]).valid()) return false;
  return true;
}

std::vector<Eigen::VectorXd> toWaypoints(const ArmProblem& problem, const og::PathGeometric& path,
                                         const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal) {
  std::vector<Eigen::VectorXd> w;
  w.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) w.push_back(problem.robotVector(path.getState(i)));
  // The endpoints bit-exact (OMPL copies them, but the contract should not hang on it).
  w.front() = q_start;
  w.back() = q_goal;
  return w;
}

ArmMotion finish(ArmMotion m, const ArmProblem& problem, ArmMotionStatus status, std::string message = {}) {
  m.status = status;
  m.message = std::move(message);
  m.checks = problem.checks();
  m.planning_s = problem.elapsed();
  if (status != ArmMotionStatus::kSolved) {
    m.waypoints.clear();
    m.method = ArmMotionMethod::kNone;
  }
  return m;
}

}  // namespace

ArmMotion planArmMotion(const robot::RobotModel& model, int arm, const Eigen::VectorXd& q_robot_start,
                        const robot::ArmVector& q_arm_goal, const RobotStateValidity& validity,
                        const ArmMotionParams& params, const std::atomic<bool>* cancel,
                        const RobotMotionCheck& motion) {
  params.validate();
  REGRIP_CHECK(arm >= 0 && arm < int(model.arms().size()), "no such arm");
  REGRIP_CHECK(q_robot_start.size() == model.variableCount(), "full joint vector expected");
  REGRIP_CHECK(q_robot_start.allFinite(), "non-finite start");
  const robot::Arm& a = model.arm(arm);
  const robot::KinematicChain& chain = a.chain;
  const int dof = chain.dof();
  REGRIP_CHECK(q_arm_goal.head(dof).allFinite(), "non-finite goal");
  REGRIP_CHECK(validity != nullptr, "no validity callback");

  const ArmProblem problem(model, arm, q_robot_start, validity, params, cancel, motion);
  robot::ArmVector q_arm_start = robot::ArmVector::Zero();
  for (int i = 0; i < dof; ++i) q_arm_start[i] = q_robot_start[a.variables[i]];
  robot::ArmVector q_goal_arm = robot::ArmVector::Zero();
  q_goal_arm.head(dof) = q_arm_goal.head(dof);
  const Eigen::VectorXd q_robot_goal = problem.robotVector(q_goal_arm);

  ArmMotion m;
  if (!chain.withinLimits(q_arm_start))
    return finish(m, problem, ArmMotionStatus::kStartInvalid, "start outside the joint limits");
  if (!chain.withinLimits(q_goal_arm))
    return finish(m, problem, ArmMotionStatus::kGoalInvalid, "goal outside the joint limits");
  if (!problem.validity()(q_robot_start)) return finish(m, problem, ArmMotionStatus::kStartInvalid, "start not valid");
  if (!problem.validity()(q_robot_goal)) return finish(m, problem, ArmMotionStatus::kGoalInvalid, "goal not valid");

  // The straight joint motion first: most transits are free, and it is what a
  // planner's path would shortcut to anyway.
  if (problem.motion(q_robot_start, q_robot_goal).valid()) {
    m.method = ArmMotionMethod::kStraight;
    m.waypoints = {q_robot_start, q_robot_goal};
    return finish(m, problem, ArmMotionStatus::kSolved);
  }

  // No per-solve info lines (as the roadmap's OMPL adapter), but never louder than
  // the caller has set.
  if (ompl::msg::getLogLevel() < ompl::msg::LOG_WARN) ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
  space->setBounds(armBounds(chain, q_arm_start, q_goal_arm));
  // Used by planners only to size steps and by OMPL's default segment counts;
  // validity of motions is ArmMotionValidator's.
  space->setLongestValidSegmentFraction(std::min(1.0, params.resolution / space->getMaximumExtent()));
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&problem](const ob::State* s) { return problem.validity()(problem.robotVector(s)); });
  si->setMotionValidator(std::make_shared<ArmMotionValidator>(si.get(), problem));
  si->setup();

  ob::ScopedState<> start(space), goal(space);
  problem.toState(q_robot_start, start.get());
  problem.toState(q_robot_goal, goal.get());
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);

  const ob::PlannerPtr planner = makePlanner(si, params.planner);
  planner->setProblemDefinition(pdef);
  planner->setup();
  // The first condition that stops the planner decides the status: a run that
  // spent its check budget is kNoPath even if the clock ran out while it stopped.
  enum class Stop { kNone, kCancel, kBudget, kTime };
  std::atomic<Stop> stop{Stop::kNone};
  const ob::PlannerTerminationCondition ptc([&problem, &stop] {
    if (stop.load() != Stop::kNone) return true;
    const Stop now = problem.cancelled()     ? Stop::kCancel
                     : problem.budgetSpent() ? Stop::kBudget
                     : problem.timedOut()    ? Stop::kTime
                                             : Stop::kNone;
    Stop expected = Stop::kNone;
    if (now != Stop::kNone) stop.compare_exchange_strong(expected, now);
    return now != Stop::kNone;
  });
  const ob::PlannerStatus solved = planner->solve(ptc);
  if (stop.load() == Stop::kCancel || problem.cancelled())
    return finish(m, problem, ArmMotionStatus::kCancelled, "cancelled while planning");
  if (solved != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
    switch (stop.load()) {
      case Stop::kTime:
        return finish(m, problem, ArmMotionStatus::kTimeout, "time budget reached while planning");
      case Stop::kBudget:
        return finish(m, problem, ArmMotionStatus::kNoPath, "check budget spent without a path");
      default:
        return finish(m, problem, ArmMotionStatus::kNoPath,
                      std::string("planner ended without a path: ") + solved.asString());
    }
  }
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  m.method = ArmMotionMethod::kPlanned;
  m.waypoints = toWaypoints(problem, *path, q_robot_start, q_robot_goal);

  if (params.shortcut) {
    // Rounds of OMPL's step-bounded simplifications until one gains nothing: each
    // is deterministic given the RNG, unlike PathSimplifier::simplify(time).
    og::PathSimplifier simplifier(si);
    og::PathGeometric shortcut(*path);
    const double t_simplify = problem.elapsed();
    bool changed = false;
    for (int round = 0; round < 20; ++round) {
      if (problem.cancelled() || problem.budgetSpent() || problem.timedOut() ||
          problem.elapsed() - t_simplify >= params.simplify_time_s)
        break;
      bool gained = simplifier.reduceVertices(shortcut);
      gained = simplifier.shortcutPath(shortcut) || gained;
      gained = simplifier.collapseCloseVertices(shortcut) || gained;
      if (!gained) break;
      changed = true;
    }
    if (problem.cancelled()) return finish(m, problem, ArmMotionStatus::kCancelled, "cancelled while shortcutting");
    if (changed) {
      // Re-checked here, segment by segment, at the resolution: the result's
      // contract must not rest on the simplifier using our motion validator for
      // every change it makes. A broken shortcut falls back to the planner's path.
      std::vector<Eigen::VectorXd> w = toWaypoints(problem, shortcut, q_robot_start, q_robot_goal);
      if (pathValid(problem, w)) {
        m.waypoints = std::move(w);
        m.shortcut = ArmShortcut::kKept;
      } else {
        m.shortcut = ArmShortcut::kRejected;
      }
    } else {
      m.shortcut = ArmShortcut::kNoGain;
    }
  }
  if (m.shortcut != ArmShortcut::kKept && !pathValid(problem, m.waypoints))
    return finish(m, problem, ArmMotionStatus::kNoPath, "the planner's path failed re-validation");
  return finish(m, problem, ArmMotionStatus::kSolved);
}

}  // namespace regrip::arm_planning
