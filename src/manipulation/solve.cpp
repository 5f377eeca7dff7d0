#include "regrip/manipulation/solve.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

#include "regrip/core/error.hpp"
#include "regrip/core/path.hpp"
#include "regrip/manipulation/plan_identity.hpp"
#include "regrip/object_planning/object_query.hpp"

namespace regrip::manipulation {

void SolveParams::validate() const {
  loop.validate();
  model.validate();
  extraction.validate();
  object.validate();
}

namespace {

using Clock = std::chrono::steady_clock;

/// The query loop's world: the roadmap, the robot and the problem.
class RobotQueryWorld : public QueryWorld {
 public:
  RobotQueryWorld(const SolveInputs& in, roadmap::LearnedCosts& costs, const SolveParams& params)
      : in_(in),
        costs_(costs),
        params_(params),
        worlds_(in.puzzle, in.problem),
        // Feasibility in the full environment: the scene and the problem's obstacles.
        checker_(in.robot.model, in.robot.X_WR, worlds_.full, in.robot.grasps),
        check_(validationInputs(in.puzzle, in.problem, in.robot, worlds_.full)),
        planner_(params.object),
        t0_(Clock::now()) {}

  ObjectPathCandidate planObjectPath() override {
    const auto q = object_planning::runObjectQuery(worlds_, in_.problem, in_.graph, costs_, params_.object, false);
    if (!q.plan.solved())
      return {{}, std::string("the lazy planner found none (") + object_planning::toString(q.plan.status) + ")"};
    return {q.path, ""};
  }
  SearchModel& searchModel(const std::vector<Configuration>& path) override { return modelFor(path); }
  std::vector<ObjectPathCandidate> planAlternatives(const std::vector<Configuration>& first, int count) override {
    // On a scratch copy of the costs: bumped along every path so far (at the
    // points a success would unbump, each bump kAlternativeBump times the planner's
    // height, enough to outweigh a detour of a few path lengths), the lazy planner
    // looks elsewhere. The learned costs are not touched.
    constexpr double kAlternativeBump = 8.0;
    roadmap::LearnedCosts scratch = costs_;
    std::vector<ObjectPathCandidate> out;
    std::vector<Configuration> last = first;
    for (int i = 0; i < count; ++i) {
      const double L = pathLength(checker_.metric(), last);
      for (int u = 0; u < params_.loop.unbump_points; ++u)
        planner_.bump(in_.graph, scratch,
                      pointAlong(checker_.metric(), last, L * (u + 0.5) / params_.loop.unbump_points),
                      kAlternativeBump);
      const auto q = object_planning::runObjectQuery(worlds_, in_.problem, in_.graph, scratch, params_.object, false);
      if (!q.plan.solved()) break;
      out.push_back({q.path, ""});
      last = q.path;
    }
    return out;
  }
  void bump(const std::vector<Configuration>& path, double s, double sign) override {
    // The loop bumps at dead ends and failed extractions, and unbumps only at the
    // evenly spaced points of a completed plan (query_loop.hpp).
    planner_.bump(in_.graph, costs_, pointAlong(checker_.metric(), path, s), sign,
                  sign > 0 ? roadmap::CostSource::kDeadEnd : roadmap::CostSource::kPlan);
  }
  ExtractOutcome extract(const std::vector<Configuration>& path, const std::vector<Hold>& holds) override {
    Extraction ex = extractPlan(modelFor(path), holds, params_.extraction);
    if (!ex.ok) {
      return {false, ex.failure->hold, ex.failure->why};
    }
    // The plan is reported solved only once the independent validator passes it
    // (docs/solve.md); a stretch it refuses fails its switch, and the search goes on.
    // What it was made with (docs/formats.md, "Plan"), so that `plan validate` and
    // `view` need only the plan and the puzzle, and refuse it for another robot file
    // or grasp set.
    plan::setPlanIdentity(ex.plan, check_.identity);
    ex.plan.joint_names = plan::jointNames(*in_.robot.model);
    if (params_.extraction.corrupt) params_.extraction.corrupt(ex.plan);
    const plan::ValidationReport report = plan::validatePlan(ex.plan, check_);
    if (!report.valid) {
      const int point = std::clamp(report.point, 0, int(ex.point_hold.size()) - 1);
      ++validation_failures_;
      return {false, ex.point_hold.empty() ? 0 : ex.point_hold[point], "the plan failed validation: " + report.str()};
    }
    plan_ = std::move(ex.plan);
    return {true, -1, ""};
  }
  void exclude(const std::vector<Configuration>& path, int arm, int grasp, double s) override {
    modelFor(path).exclude(arm, grasp, s);
  }
  double elapsed() const override { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

  plan::Plan takePlan() { return std::move(plan_); }
  int validationFailures() const { return validation_failures_; }

 private:
  const SolveInputs& in_;
  roadmap::LearnedCosts& costs_;
  const SolveParams& params_;
  object_planning::ProblemWorlds worlds_;
  grasps::GraspChecker checker_;
  plan::ValidationInputs check_;  // points at worlds_.full
  int validation_failures_ = 0;
  object_planning::LazyPlanner planner_;
  Clock::time_point t0_;
  /// The model of `path`, made on first use (paths are compared exactly: the loop
  /// passes the very vectors it was given).
  GraspLayerModel& modelFor(const std::vector<Configuration>& path) {
    for (const auto& m : models_)
      if (m->path().size() == path.size() &&
          std::equal(path.begin(), path.end(), m->path().begin(), [](const Configuration& a, const Configuration& b) {
            return a.p == b.p && a.q.coeffs() == b.q.coeffs();
          }))
        return *m;
    models_.push_back(std::make_unique<GraspLayerModel>(checker_, in_.graph, in_.zones, path, params_.model));
    return *models_.back();
  }
  std::vector<std::unique_ptr<GraspLayerModel>> models_;
  plan::Plan plan_;
};

}  // namespace

SolveResult solve(const SolveInputs& in, roadmap::LearnedCosts& costs, const SolveParams& params) {
  params.validate();
  RobotQueryWorld world(in, costs, params);
  SolveResult out;
  out.outcome = runQuery(world, params.loop);
  out.total_s = world.elapsed();
  for (const PathAttempt& a : out.outcome.attempts) {
    out.puzzle_plan_s += a.object_s;
    out.grasp_selection_s += a.search_s;
    out.plan_extraction_s += a.extraction_s;
    out.dead_ends += a.dead_ends;
    out.grasps_tested += a.grasps_tested;
    if (a.solved) out.switches = a.switches;
  }
  out.validation_failures = world.validationFailures();
  if (!out.solved()) return out;
  out.plan = world.takePlan();
  plan::Plan& p = out.plan;
  p.summary.status = "solved";
  p.summary.puzzle_plan_s = out.puzzle_plan_s;
  p.summary.grasp_selection_s = out.grasp_selection_s;
  p.summary.plan_extraction_s = out.plan_extraction_s;
  p.summary.grasp_switches = out.switches;
  p.summary.object_paths_tried = int(out.outcome.attempts.size());
  p.summary.dead_ends = out.dead_ends;
  p.summary.grasps_tested = out.grasps_tested;
  return out;
}

}  // namespace regrip::manipulation
