#include "regrip/manipulation/solve.hpp"

#include <chrono>
#include <memory>

#include "regrip/core/error.hpp"
#include "regrip/core/path.hpp"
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
        planner_(params.object),
        t0_(Clock::now()) {}

  ObjectPathCandidate planObjectPath() override {
    const auto q = object_planning::runObjectQuery(worlds_, in_.problem, in_.graph, costs_, params_.object, false);
    if (!q.plan.solved())
      return {{}, std::string("the lazy planner found none (") + object_planning::toString(q.plan.status) + ")"};
    return {q.path, ""};
  }
  SearchModel& searchModel(const std::vector<Configuration>& path) override {
    model_ = std::make_unique<GraspLayerModel>(checker_, in_.graph, in_.zones, path, params_.model);
    return *model_;
  }
  void bump(const std::vector<Configuration>& path, double s, double sign) override {
    planner_.bump(in_.graph, costs_, pointAlong(checker_.metric(), path, s), sign);
  }
  ExtractOutcome extract(const std::vector<Hold>& holds) override {
    Extraction ex = extractPlan(*model_, holds, params_.extraction);
    if (!ex.ok) {
      return {false, ex.failure->hold, ex.failure->why};
    }
    plan_ = std::move(ex.plan);
    return {true, -1, ""};
  }
  void exclude(int arm, int grasp, double s) override { model_->exclude(arm, grasp, s); }
  double elapsed() const override { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

  plan::Plan takePlan() { return std::move(plan_); }

 private:
  const SolveInputs& in_;
  roadmap::LearnedCosts& costs_;
  const SolveParams& params_;
  object_planning::ProblemWorlds worlds_;
  grasps::GraspChecker checker_;
  object_planning::LazyPlanner planner_;
  Clock::time_point t0_;
  std::unique_ptr<GraspLayerModel> model_;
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
  if (!out.solved()) return out;
  out.plan = world.takePlan();
  plan::Plan& p = out.plan;
  p.problem = in.problem.name;
  p.puzzle = {in.puzzle.scene.name, in.puzzle.scene.geometryHash()};
  p.robot = in.robot.model->name();
  p.joint_names = plan::jointNames(*in.robot.model);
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
