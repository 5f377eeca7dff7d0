// regrip bench solve: the manipulation level measured as in paper Table I
// (docs/benchmarks.md, "Manipulation level"): per problem and m, runs from zero
// learned costs, the three stage times, the search's counts, and the search's
// overhead against just verifying the sequence it found.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "regrip/core/error.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/manipulation/solve.hpp"
#include "regrip/manipulation/store_setup.hpp"
#include "regrip/manipulation/verify_sequence.hpp"
#include "regrip/object_planning/object_query.hpp"
#include "regrip/ompl_support/seed.hpp"
#include "regrip/roadmap/learned_costs.hpp"
#include "regrip/roadmap/store.hpp"

namespace regrip::app {

namespace {

struct BenchSolveOptions {
  std::string puzzle, robot, store, records, evaluation = "sequential";
  std::vector<std::string> problems{"change", "flip", "dhook", "change_obstacle"};
  std::vector<std::string> ms{"8", "all"};
  int runs = 5, threads = 1, max_paths = 8;
  double time_s = 120;
  bool json = false;
};

/// Mean and sample standard deviation.
struct Stat {
  double mean = 0, sd = 0;
};
Stat stat(const std::vector<double>& v) {
  Stat s;
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= double(v.size());
  if (v.size() > 1) {
    double q = 0;
    for (double x : v) q += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(q / double(v.size() - 1));
  }
  return s;
}

nlohmann::json statJson(const std::vector<double>& v) {
  const Stat s = stat(v);
  return {{"mean", s.mean}, {"sd", s.sd}};
}

/// What one run measured.
struct RunRecord {
  bool solved = false;
  double puzzle_plan_s = 0, grasp_selection_s = 0, plan_extraction_s = 0, total_s = 0, verify_s = 0;
  int switches = 0, grasps_tested = 0, dead_ends = 0, paths = 0;
  std::array<int, manipulation::kGraspVerdicts> verdicts{};
  std::string verification = "not_run";
};

nlohmann::json holdsJson(const std::vector<manipulation::Hold>& holds) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& h : holds) a.push_back({{"arm", h.arm}, {"grasp", h.grasp}, {"from", h.from}, {"to", h.to}});
  return a;
}

nlohmann::json verdictsJson(const std::array<double, manipulation::kGraspVerdicts>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < manipulation::kGraspVerdicts; ++i)
    if (v[i] > 0) j[manipulation::toString(manipulation::GraspVerdict(i))] = v[i];
  return j;
}

void benchSolve(const BenchSolveOptions& o) {
  using Clock = std::chrono::steady_clock;
  if (o.runs < 1) throw InputError("", "--runs", "must be at least 1");
  manipulation::SolveParams base;
  base.loop.search.evaluation = parseEvaluationOption(o.evaluation);
  base.loop.search.threads = o.threads;
  base.loop.time_budget_s = o.time_s;
  base.loop.max_object_paths = o.max_paths;
  std::vector<int> ms;
  for (const auto& m : o.ms) ms.push_back(parseMOption(m));
  base.validate();

  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  for (const auto& name : o.problems) scene::validateProblem(pz, pz.problems.get(name));  // bad input before any run
  const grasps::PuzzleRobot robot = grasps::loadPuzzleRobot(pz, o.robot);
  // As `regrip solve` does: without --store, the puzzle's store in the user cache, built once.
  const std::filesystem::path file = solveStoreOrDefault(o.store, pz, robot, 1);
  auto store = roadmap::RoadmapStore::open(file, pz.scene.geometryHash(), false);
  const auto qs = manipulation::loadQueryStore(store, pz, robot);
  const roadmap::LearnedCosts fresh = roadmap::LearnedCosts::zeros(qs.graph);
  // Lockstep restarts the discretisation at chunk boundaries (grasp_sequence.hpp):
  // its reaches may differ from one follow by less than a resolution step.
  manipulation::VerifyParams vp;
  if (base.loop.search.evaluation == manipulation::Evaluation::kLockstep)
    vp.reach_tolerance = pz.scene.motion_resolution;

  std::ofstream rec;
  if (!o.records.empty()) {
    rec.open(o.records, std::ios::app);
    if (!rec) throw InputError(o.records, "", "cannot open the records file for writing");
  }
  nlohmann::json cells = nlohmann::json::array();
  nlohmann::json ratios = nlohmann::json::object();
  if (!o.json)
    std::printf(
        "store %s; %d run(s) a cell from zero learned costs; evaluation %s, threads %d\n"
        "%-16s %4s %6s | %-15s %-15s %-15s | %-9s %7s %5s %5s | %9s %8s\n",
        file.c_str(), o.runs, o.evaluation.c_str(), o.threads, "problem", "m", "solved", "puzzle plan s",
        "grasp select s", "extraction s", "switches", "tested", "dead", "paths", "verify s", "overhead");
  for (const auto& name : o.problems) {
    const scene::Problem& problem = pz.problems.get(name);
    // The verification's model sees what the search's did: the scene with the
    // problem's obstacles (solve.cpp, RobotQueryWorld).
    const object_planning::ProblemWorlds worlds(pz, problem);
    const grasps::GraspChecker checker(robot.model, robot.X_WR, worlds.full, robot.grasps);
    const manipulation::SolveInputs in{pz, problem, robot, qs.graph, qs.zones};
    std::map<int, double> selection_mean;  // m -> mean grasp selection [s]
    for (std::size_t mi = 0; mi < ms.size(); ++mi) {
      std::vector<RunRecord> runs;
      for (int r = 1; r <= o.runs; ++r) {
        // Run r with seed r (OMPL ignores seed 0): IK restarts and arm planning.
        manipulation::SolveParams params = base;
        params.loop.search.m = ms[mi];
        params.model.seed = std::uint64_t(r);
        ompl_support::seedOmpl(std::uint32_t(r));
        roadmap::LearnedCosts costs = fresh;  // nothing kept between runs (paper Table I)
        const auto res = manipulation::solve(in, costs, params);
        RunRecord rr;
        rr.solved = res.solved();
        rr.puzzle_plan_s = res.puzzle_plan_s;
        rr.grasp_selection_s = res.grasp_selection_s;
        rr.plan_extraction_s = res.plan_extraction_s;
        rr.total_s = res.total_s;
        rr.switches = res.switches;
        rr.grasps_tested = res.grasps_tested;
        rr.dead_ends = res.dead_ends;
        rr.paths = int(res.outcome.attempts.size());
        for (const auto& a : res.outcome.attempts)
          for (int v = 0; v < manipulation::kGraspVerdicts; ++v) rr.verdicts[v] += a.verdicts[v];
        std::string why;
        if (rr.solved) {
          // The same model on the same path, answering the same seeded questions.
          const manipulation::GraspLayerModel model(checker, qs.graph, qs.zones, res.outcome.path, params.model);
          const auto t = Clock::now();
          const auto v = manipulation::verifySequence(model, res.outcome.holds, vp);
          rr.verify_s = std::chrono::duration<double>(Clock::now() - t).count();
          rr.verification = manipulation::toString(v.status);
          why = v.why;
        }
        if (rec) {
          nlohmann::json verdicts = nlohmann::json::object();
          for (int v = 0; v < manipulation::kGraspVerdicts; ++v)
            if (rr.verdicts[v]) verdicts[manipulation::toString(manipulation::GraspVerdict(v))] = rr.verdicts[v];
          rec << nlohmann::json{{"bench", "solve"},
                                {"problem", name},
                                {"m", o.ms[mi]},
                                {"run", r},
                                {"seed", r},
                                {"evaluation", o.evaluation},
                                {"threads", o.threads},
                                {"status", manipulation::toString(res.outcome.status)},
                                {"solved", rr.solved},
                                {"puzzle_plan_s", rr.puzzle_plan_s},
                                {"grasp_selection_s", rr.grasp_selection_s},
                                {"plan_extraction_s", rr.plan_extraction_s},
                                {"total_s", rr.total_s},
                                {"grasp_switches", rr.switches},
                                {"grasps_tested", rr.grasps_tested},
                                {"grasp_checks", verdicts},
                                {"dead_ends", rr.dead_ends},
                                {"object_paths_tried", rr.paths},
                                {"verify_s", rr.verify_s},
                                {"verification", rr.verification},
                                {"verification_why", why},
                                {"plan_points", res.plan.points.size()},
                                {"plan_duration_s",
                                 res.plan.points.empty() ? 0.0 : res.plan.points.back().time_from_start},
                                {"holds", holdsJson(res.outcome.holds)}}
                     .dump()
              << "\n";
          rec.flush();
        }
        std::fprintf(stderr, "  %s m=%s run %d/%d: %s, selection %.3f s, extraction %.3f s, %d switch(es)%s%s\n",
                     name.c_str(), o.ms[mi].c_str(), r, o.runs, manipulation::toString(res.outcome.status),
                     rr.grasp_selection_s, rr.plan_extraction_s, rr.switches, rr.solved ? ", verification " : "",
                     rr.solved ? rr.verification.c_str() : "");
        runs.push_back(rr);
      }
      // Means over the solved runs (an unsolved run has no sequence to verify and
      // its stage times measure a failure); solved counts say how many.
      std::vector<double> pp, gs, pe, sw, gt, de, pa, vs;
      std::array<double, manipulation::kGraspVerdicts> verdicts{};
      int solved = 0, verified = 0;
      for (const auto& rr : runs) {
        if (!rr.solved) continue;
        ++solved;
        verified += rr.verification == "holds";
        pp.push_back(rr.puzzle_plan_s);
        gs.push_back(rr.grasp_selection_s);
        pe.push_back(rr.plan_extraction_s);
        sw.push_back(rr.switches);
        gt.push_back(rr.grasps_tested);
        de.push_back(rr.dead_ends);
        pa.push_back(rr.paths);
        vs.push_back(rr.verify_s);
        for (int v = 0; v < manipulation::kGraspVerdicts; ++v) verdicts[v] += rr.verdicts[v];
      }
      for (double& v : verdicts) v = solved ? v / solved : 0;
      const double overhead = stat(vs).mean > 0 ? stat(gs).mean / stat(vs).mean : 0;
      selection_mean[ms[mi]] = stat(gs).mean;
      cells.push_back({{"problem", name},
                       {"m", o.ms[mi]},
                       {"evaluation", o.evaluation},
                       {"threads", o.threads},
                       {"runs", o.runs},
                       {"solved", solved},
                       {"verified", verified},
                       {"puzzle_plan_s", statJson(pp)},
                       {"grasp_selection_s", statJson(gs)},
                       {"plan_extraction_s", statJson(pe)},
                       {"grasp_switches", statJson(sw)},
                       {"grasps_tested", statJson(gt)},
                       {"dead_ends", statJson(de)},
                       {"object_paths_tried", statJson(pa)},
                       {"verify_s", statJson(vs)},
                       {"overhead", overhead},
                       {"grasp_checks_mean", verdictsJson(verdicts)}});
      if (!o.json) {
        auto ms_sd = [](const std::vector<double>& v) {
          char b[32];
          std::snprintf(b, sizeof b, "%.3f ± %.3f", stat(v).mean, stat(v).sd);
          return std::string(b);
        };
        std::printf("%-16s %4s %3d/%-2d | %-15s %-15s %-15s | %4.1f±%-4.1f %7.0f %5.1f %5.1f | %9.4f %7.1fx\n",
                    name.c_str(), o.ms[mi].c_str(), solved, o.runs, ms_sd(pp).c_str(), ms_sd(gs).c_str(),
                    ms_sd(pe).c_str(), stat(sw).mean, stat(sw).sd, stat(gt).mean, stat(de).mean, stat(pa).mean,
                    stat(vs).mean, overhead);
        std::fflush(stdout);
      }
    }
    // The paper's ratio m = infinity / m = 8 (Table I), from the same process.
    if (selection_mean.count(0) && selection_mean.count(8) && selection_mean[8] > 0)
      ratios[name] = selection_mean[0] / selection_mean[8];
  }
  if (o.json) {
    std::cout << nlohmann::json{{"store", file.string()}, {"cells", cells}, {"ratio_all_over_8", ratios}}.dump(2)
              << "\n";
  } else {
    for (const auto& [name, r] : ratios.items())
      std::printf("grasp selection m = all / m = 8: %-16s %.2fx\n", name.c_str(), r.get<double>());
  }
}

}  // namespace

void addSolveBenchCommands(CLI::App& bench) {
  static BenchSolveOptions o;
  auto* s = bench.add_subcommand(
      "solve", "the manipulation level as in paper Table I: runs per problem and m from zero learned costs");
  addPuzzleOption(*s, o.puzzle);
  addRobotOption(*s, o.robot);
  s->add_option("--store", o.store, "roadmap store with zones (default: the one `regrip solve` uses, built once)");
  s->add_option("--problem", o.problems, "problem name(s); default: change flip dhook change_obstacle");
  s->add_option("--runs", o.runs, "runs per problem and m; run r uses seed r")->capture_default_str();
  s->add_option("--m", o.ms, "m value(s): numbers or 'all'; default: 8 all");
  s->add_option("--threads", o.threads, "threads for the candidates of a selection (0: all cores)")
      ->capture_default_str();
  s->add_option("--evaluation", o.evaluation, "candidate evaluation: sequential or lockstep")->capture_default_str();
  s->add_option("--time", o.time_s, "time budget of each query [s]")->capture_default_str();
  s->add_option("--max-paths", o.max_paths, "object paths tried before a query gives up")->capture_default_str();
  s->add_flag("--json", o.json, "print the summary as JSON: one object per problem and m, and the ratios");
  s->add_option("--records", o.records, "append one JSON line per run to this file");
  s->callback([] { benchSolve(o); });
}

}  // namespace regrip::app
