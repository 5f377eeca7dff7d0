#include "regrip/manipulation/bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "regrip/core/error.hpp"
#include "regrip/core/path.hpp"
#include "regrip/grasps/feasibility.hpp"
#include "regrip/manipulation/grasp_layer_model.hpp"
#include "regrip/object_planning/object_query.hpp"
#include "regrip/ompl_support/seed.hpp"

namespace regrip::manipulation {

MeanSd meanSd(const std::vector<double>& values) {
  MeanSd s;
  if (values.empty()) return s;
  for (double x : values) s.mean += x;
  s.mean /= double(values.size());
  if (values.size() > 1) {
    double q = 0;
    for (double x : values) q += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(q / double(values.size() - 1));
  }
  return s;
}

/// The verification's model sees what the search's did: the scene with the
/// problem's obstacles (solve.cpp, RobotQueryWorld).
struct ProblemBench::Checking {
  object_planning::ProblemWorlds worlds;
  grasps::GraspChecker checker;
  Checking(const BenchSetup& s, const scene::Problem& problem)
      : worlds(s.puzzle, problem), checker(s.robot.model, s.robot.X_WR, worlds.full, s.robot.grasps) {}
};

ProblemBench::ProblemBench(const BenchSetup& setup, const scene::Problem& problem) : setup_(setup), problem_(problem) {
  scene::validateProblem(setup.puzzle, problem);
  checking_ = std::make_unique<Checking>(setup, problem_);
}

ProblemBench::~ProblemBench() = default;

namespace {

/// The roadmap vertex at exactly `X`, or -1. The lazy planner's path is start,
/// the roadmap's own vertex poses, goal (object_query.hpp, without shortcutting).
int vertexAt(const roadmap::Graph& graph, const Configuration& X) {
  for (int v = 0; v < graph.vertexCount(); ++v) {
    const Configuration& V = graph.vertex(v);
    if (V.p == X.p && V.q.coeffs() == X.q.coeffs()) return v;
  }
  return -1;
}

}  // namespace

BenchRun ProblemBench::run(roadmap::LearnedCosts& costs, SolveParams params, int run, std::uint64_t seed,
                           bool verify) const {
  using Clock = std::chrono::steady_clock;
  params.model.seed = seed;
  ompl_support::seedOmpl(std::uint32_t(seed));
  const SolveInputs in{setup_.puzzle, problem_, setup_.robot, setup_.graph, setup_.zones};
  const SolveResult res = solve(in, costs, params);

  BenchRun r;
  r.problem = problem_.name;
  r.m = params.loop.search.m;
  r.run = run;
  r.seed = seed;
  r.status = res.outcome.status;
  r.reason = res.outcome.reason;
  r.puzzle_plan_s = res.puzzle_plan_s;
  r.grasp_selection_s = res.grasp_selection_s;
  r.plan_extraction_s = res.plan_extraction_s;
  r.total_s = res.total_s;
  r.switches = res.switches;
  r.grasps_tested = res.grasps_tested;
  r.dead_ends = res.dead_ends;
  r.attempts = res.outcome.attempts;
  for (const auto& a : r.attempts)
    for (int v = 0; v < kGraspVerdicts; ++v) r.verdicts[v] += a.verdicts[v];
  if (!r.solved()) return r;

  r.path = res.outcome.path;
  for (std::size_t i = 1; i + 1 < r.path.size(); ++i) r.path_vertices.push_back(vertexAt(setup_.graph, r.path[i]));
  r.path_length = pathLength(setup_.graph.metric(), r.path);
  r.holds = res.outcome.holds;
  r.plan_points = res.plan.points.size();
  r.plan_duration_s = res.plan.points.empty() ? 0.0 : res.plan.points.back().time_from_start;
  if (verify) {
    // Lockstep restarts the discretisation at chunk boundaries (grasp_sequence.hpp):
    // its reaches may differ from one follow by less than a resolution step.
    VerifyParams vp;
    if (params.loop.search.evaluation == Evaluation::kLockstep)
      vp.reach_tolerance = setup_.puzzle.scene.motion_resolution;
    // The same model on the same path, answering the same seeded questions.
    const GraspLayerModel model(checking_->checker, setup_.graph, setup_.zones, r.path, params.model);
    const auto t = Clock::now();
    const auto v = verifySequence(model, r.holds, vp);
    r.verify_s = std::chrono::duration<double>(Clock::now() - t).count();
    r.verification = v.status;
    r.verification_why = v.why;
  }
  return r;
}

CellSummary summarizeCell(const std::vector<BenchRun>& runs) {
  CellSummary c;
  c.runs = int(runs.size());
  std::vector<double> pp, gs, pe, sw, gt, de, pa, vs;
  for (const BenchRun& r : runs) {
    if (!r.solved()) continue;
    ++c.solved;
    c.verified += r.verification == VerifyStatus::kHolds;
    pp.push_back(r.puzzle_plan_s);
    gs.push_back(r.grasp_selection_s);
    pe.push_back(r.plan_extraction_s);
    sw.push_back(r.switches);
    gt.push_back(r.grasps_tested);
    de.push_back(r.dead_ends);
    pa.push_back(double(r.attempts.size()));
    if (r.verification) vs.push_back(r.verify_s);
    for (int v = 0; v < kGraspVerdicts; ++v) c.verdicts_mean[v] += r.verdicts[v];
  }
  for (double& v : c.verdicts_mean) v = c.solved ? v / c.solved : 0;
  c.puzzle_plan_s = meanSd(pp);
  c.grasp_selection_s = meanSd(gs);
  c.plan_extraction_s = meanSd(pe);
  c.switches = meanSd(sw);
  c.grasps_tested = meanSd(gt);
  c.dead_ends = meanSd(de);
  c.object_paths = meanSd(pa);
  c.verify_s = meanSd(vs);
  if (!sw.empty()) {
    c.switches_min = int(*std::min_element(sw.begin(), sw.end()));
    c.switches_max = int(*std::max_element(sw.begin(), sw.end()));
  }
  c.overhead = c.verify_s.mean > 0 ? c.grasp_selection_s.mean / c.verify_s.mean : 0;
  return c;
}

void SolveBenchParams::validate() const {
  base.validate();
  if (runs < 1) throw InputError("", "--runs", "must be at least 1");
  if (problems.empty()) throw InputError("", "--problem", "give at least one problem");
  if (ms.empty()) throw InputError("", "--m", "give at least one m");
  for (int m : ms)
    if (m < 0) throw InputError("", "--m", "must be a positive number of grasps or 'all'");
}

std::vector<BenchCell> runSolveBench(const BenchSetup& setup, const SolveBenchParams& params,
                                     const SolveBenchReport& report) {
  params.validate();
  std::vector<std::unique_ptr<ProblemBench>> benches;  // bad input before any run
  for (const auto& name : params.problems)
    benches.push_back(std::make_unique<ProblemBench>(setup, setup.puzzle.problems.get(name)));
  const roadmap::LearnedCosts fresh = roadmap::LearnedCosts::zeros(setup.graph);
  std::vector<BenchCell> cells;
  for (const auto& bench : benches) {
    for (int m : params.ms) {
      BenchCell cell{bench->problem().name, m, {}, {}};
      SolveParams p = params.base;
      p.loop.search.m = m;
      for (int r = 1; r <= params.runs; ++r) {
        roadmap::LearnedCosts costs = fresh;  // nothing kept between runs (paper Table I)
        cell.runs.push_back(bench->run(costs, p, r, std::uint64_t(r), params.verify));
        if (report.run) report.run(cell.runs.back());
      }
      cell.summary = summarizeCell(cell.runs);
      if (report.cell) report.cell(cell);
      cells.push_back(std::move(cell));
    }
  }
  return cells;
}

std::map<std::string, double> selectionRatios(const std::vector<BenchCell>& cells, int m_small) {
  std::map<std::string, double> all, small, out;
  for (const BenchCell& c : cells) {
    if (c.m == 0) all[c.problem] = c.summary.grasp_selection_s.mean;
    if (c.m == m_small) small[c.problem] = c.summary.grasp_selection_s.mean;
  }
  for (const auto& [name, a] : all)
    if (small.count(name) && small[name] > 0) out[name] = a / small[name];
  return out;
}

}  // namespace regrip::manipulation
