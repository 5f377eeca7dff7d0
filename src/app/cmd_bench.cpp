// regrip bench ompl: how hard is the object-only puzzle for OMPL's planners?
// (paper section IV-B: "several minutes of searching did not provide solutions")
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "regrip/core/error.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app {

namespace {

struct BenchOmplOptions {
  std::string puzzle;
  std::vector<std::string> problems{"change", "flip", "dhook"};
  std::vector<std::string> planners{"RRTConnect"};
  double time_s = 60;
  int runs = 5;
  std::uint32_t seed = 1;
  bool json = false;
  std::string records;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void benchOmpl(const BenchOmplOptions& o) {
  if (!(o.time_s > 0)) throw InputError("", "--time", "must be positive");
  if (o.runs < 1) throw InputError("", "--runs", "must be at least 1");
  for (const auto& p : o.planners)
    if (std::find(roadmap::omplPlannerNames().begin(), roadmap::omplPlannerNames().end(), p) ==
        roadmap::omplPlannerNames().end())
      throw InputError("", "--planner", "unknown planner '" + p + "'");
  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  roadmap::seedOmpl(o.seed);
  std::ofstream rec;
  if (!o.records.empty()) {
    rec.open(o.records, std::ios::app);
    if (!rec) throw InputError(o.records, "", "cannot open the records file for writing");
  }
  nlohmann::json summary = nlohmann::json::array();
  if (!o.json)
    std::printf("%-12s %-16s %5s %7s %11s %17s   (budget %g s a run; unsolved runs count as the budget)\n", "planner",
                "problem", "runs", "solved", "median_s", "collision_checks", o.time_s);
  for (const auto& name : o.problems) {
    const scene::Problem& problem = pz.problems.get(name);
    scene::validateProblem(pz, problem);
    const auto world = pz.worldFor(problem);
    for (const auto& planner : o.planners) {
      std::vector<double> times, checks;
      int solved = 0;
      for (int r = 0; r < o.runs; ++r) {
        const auto run = roadmap::runOmplPlanner(world, problem.start, problem.goal, planner, o.time_s);
        solved += run.solved;
        times.push_back(run.solved ? run.seconds : o.time_s);
        checks.push_back(double(run.state_checks));
        if (rec)
          rec << nlohmann::json{{"bench", "ompl"},      {"planner", planner},     {"problem", name},
                                {"run", r},             {"solved", run.solved},   {"seconds", run.seconds},
                                {"budget_s", o.time_s}, {"collision_checks", run.state_checks}, {"seed", o.seed}}
                     .dump()
              << "\n";
        if (!o.json)
          std::fprintf(stderr, "  %s %s run %d/%d: %s in %.2f s, %llu checks\n", planner.c_str(), name.c_str(), r + 1,
                       o.runs, run.solved ? "solved" : "not solved", run.seconds,
                       static_cast<unsigned long long>(run.state_checks));
      }
      const nlohmann::json row{{"planner", planner},       {"problem", name},
                               {"runs", o.runs},           {"solved", solved},
                               {"median_s", median(times)}, {"collision_checks", std::llround(median(checks))},
                               {"budget_s", o.time_s}};
      summary.push_back(row);
      if (!o.json)
        std::printf("%-12s %-16s %5d %7d %11.2f %17lld\n", planner.c_str(), name.c_str(), o.runs, solved,
                    median(times), std::llround(median(checks)));
      std::fflush(stdout);
    }
  }
  if (o.json) std::cout << summary.dump(2) << "\n";
}

}  // namespace

void addBenchCommands(CLI::App& app) {
  auto* b = app.add_subcommand("bench", "benchmarks (timings live here, never in tests)");
  b->require_subcommand(1);
  static BenchOmplOptions o;
  auto* om = b->add_subcommand("ompl", "run OMPL planners directly on the object-only problem, with our collision checking");
  addPuzzleOption(*om, o.puzzle);
  om->add_option("--problem", o.problems, "problem name(s); default: change flip dhook");
  om->add_option("--planner", o.planners, "planner name(s): RRTConnect BiTRRT BKPIECE1 KPIECE1 PRM LazyPRM RRT SBL");
  om->add_option("--time", o.time_s, "wall-time budget per run [s]")->capture_default_str();
  om->add_option("--runs", o.runs, "runs per planner and problem")->capture_default_str();
  om->add_option("--seed", o.seed, "seed of OMPL's generator")->capture_default_str();
  om->add_flag("--json", o.json, "print the summary as JSON: one object per planner and problem");
  om->add_option("--records", o.records, "append one JSON line per run to this file");
  om->callback([] { benchOmpl(o); });
  addRobotBenchCommands(*b);
}

}  // namespace regrip::app
