// regrip bench ompl | object (bench solve: cmd_bench_solve.cpp): how hard is the object-only puzzle for OMPL's
// planners? (paper section IV-B: "several minutes of searching did not provide solutions")
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "regrip/core/error.hpp"
#include "regrip/object_planning/object_query.hpp"
#include "regrip/roadmap/grow_session.hpp"
#include "regrip/roadmap/learned_costs.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"
#include "regrip/roadmap/store.hpp"
#include "regrip/scene/keyframes.hpp"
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
          rec << nlohmann::json{{"bench", "ompl"},      {"planner", planner},
                                {"problem", name},      {"run", r},
                                {"solved", run.solved}, {"seconds", run.seconds},
                                {"budget_s", o.time_s}, {"collision_checks", run.state_checks},
                                {"seed", o.seed}}
                     .dump()
              << "\n";
        if (!o.json)
          std::fprintf(stderr, "  %s %s run %d/%d: %s in %.2f s, %llu checks\n", planner.c_str(), name.c_str(), r + 1,
                       o.runs, run.solved ? "solved" : "not solved", run.seconds,
                       static_cast<unsigned long long>(run.state_checks));
      }
      const nlohmann::json row{
          {"planner", planner},  {"problem", name},           {"runs", o.runs},
          {"solved", solved},    {"median_s", median(times)}, {"collision_checks", std::llround(median(checks))},
          {"budget_s", o.time_s}};
      summary.push_back(row);
      if (!o.json)
        std::printf("%-12s %-16s %5d %7d %11.2f %17lld\n", planner.c_str(), name.c_str(), o.runs, solved, median(times),
                    std::llround(median(checks)));
      std::fflush(stdout);
    }
  }
  if (o.json) std::cout << summary.dump(2) << "\n";
}

struct BenchObjectOptions {
  std::string puzzle, store;
  std::vector<std::string> problems{"change", "flip", "dhook", "change_obstacle"};
  std::vector<std::string> planners{"RRTConnect"};
  int runs = 200, ompl_runs = 3;
  double ompl_time_s = 10;
  std::uint32_t seed = 1;
  bool json = false;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

/// The roadmap `bench object` plans on: from a store, or grown here from the
/// puzzle's operator queries (timed).
struct BenchRoadmap {
  roadmap::Graph graph;
  double build_s = 0;
  std::string source;
};

BenchRoadmap benchRoadmap(const scene::Puzzle& pz, const std::filesystem::path& dir, const std::string& store_file) {
  using Clock = std::chrono::steady_clock;
  const auto world = pz.scene.world();
  BenchRoadmap b{roadmap::Graph(world.metric()), 0, ""};
  if (!store_file.empty()) {
    auto store = roadmap::RoadmapStore::open(store_file, pz.scene.geometryHash(), false);
    b.graph = store.loadGraph(world.metric());
    b.build_s = std::stod(store.metadata("build_seconds", "0"));
    b.source = store_file;
    return b;
  }
  const auto t = Clock::now();
  roadmap::GrowQueries queries;
  queries.file = (dir / "queries.yaml").string();
  queries.chains = scene::loadQueries(queries.file);
  roadmap::growRoadmap(world, roadmap::GrowParams{}, b.graph, queries);
  b.build_s = std::chrono::duration<double>(Clock::now() - t).count();
  b.source = "operator queries (queries.yaml), grown in this process";
  return b;
}

/// `runs` object queries of one problem, each from fresh (zero) learned costs:
/// paper Table I, nothing learned. The roadmap itself is shared, read-only.
struct OursRuns {
  std::vector<double> ms;
  int solved = 0;
  double length = 0;
};

OursRuns runOurs(const object_planning::ProblemWorlds& worlds, const scene::Problem& problem,
                 const roadmap::Graph& graph, int runs) {
  OursRuns out;
  const roadmap::LearnedCosts fresh = roadmap::LearnedCosts::zeros(graph);
  for (int r = 0; r < runs; ++r) {
    roadmap::LearnedCosts costs = fresh;
    const auto res =
        object_planning::runObjectQuery(worlds, problem, graph, costs, object_planning::LazyPlannerParams{}, false);
    out.ms.push_back(1e3 * res.total_s);
    out.solved += res.plan.solved();
    out.length = res.length;
  }
  return out;
}

/// OMPL's planner on the same problem: (solved runs, median seconds with unsolved
/// runs counted at the budget).
std::pair<int, double> runOmpl(const object_planning::ProblemWorlds& worlds, const scene::Problem& problem,
                               const std::string& planner, int runs, double time_s) {
  std::vector<double> times;
  int solved = 0;
  for (int r = 0; r < runs; ++r) {
    const auto run = roadmap::runOmplPlanner(worlds.full, problem.start, problem.goal, planner, time_s);
    solved += run.solved;
    times.push_back(run.solved ? run.seconds : time_s);
  }
  return {solved, median(times)};
}

void benchObject(const BenchObjectOptions& o) {
  if (o.runs < 1) throw InputError("", "--runs", "must be at least 1");
  if (o.ompl_runs < 0) throw InputError("", "--ompl-runs", "must be >= 0");
  const auto dir = puzzleDirOrDefault(o.puzzle);
  const scene::Puzzle pz = scene::loadPuzzle(dir);
  roadmap::seedOmpl(o.seed);
  const BenchRoadmap rm = benchRoadmap(pz, dir, o.store);
  const roadmap::Graph& graph = rm.graph;
  nlohmann::json rows = nlohmann::json::array();
  if (!o.json)
    std::printf(
        "roadmap: %s: %d vertices, %d edges, built in %.2f s\n"
        "%-16s %6s %7s %11s %11s %9s | %-11s %5s %7s %10s %10s\n",
        rm.source.c_str(), graph.vertexCount(), graph.edgeCount(), rm.build_s, "problem", "runs", "solved", "median_ms",
        "p95_ms", "length", "ompl", "runs", "solved", "median_s", "ratio");
  for (const auto& name : o.problems) {
    const scene::Problem& problem = pz.problems.get(name);
    scene::validateProblem(pz, problem);
    const object_planning::ProblemWorlds worlds(pz, problem);
    const OursRuns ours = runOurs(worlds, problem, graph, o.runs);
    const double ours_s = percentile(ours.ms, 0.5) / 1e3;
    for (const auto& planner : o.planners) {
      const auto [ompl_solved, ompl_median] = runOmpl(worlds, problem, planner, o.ompl_runs, o.ompl_time_s);
      // With unsolved runs counted at the budget, the ratio is a lower bound.
      const bool bound = ompl_solved * 2 <= o.ompl_runs;
      const double ratio = o.ompl_runs ? ompl_median / ours_s : 0.0;
      rows.push_back({{"problem", name},
                      {"runs", o.runs},
                      {"solved", ours.solved},
                      {"median_ms", percentile(ours.ms, 0.5)},
                      {"p95_ms", percentile(ours.ms, 0.95)},
                      {"length", ours.length},
                      {"roadmap_vertices", graph.vertexCount()},
                      {"roadmap_build_s", rm.build_s},
                      {"ompl_planner", planner},
                      {"ompl_runs", o.ompl_runs},
                      {"ompl_solved", ompl_solved},
                      {"ompl_median_s", ompl_median},
                      {"ompl_budget_s", o.ompl_time_s},
                      {"ratio", ratio},
                      {"ratio_is_lower_bound", bound}});
      if (!o.json)
        std::printf("%-16s %6d %7d %11.3f %11.3f %9.4f | %-11s %5d %7d %10.2f %9s%.0f\n", name.c_str(), o.runs,
                    ours.solved, percentile(ours.ms, 0.5), percentile(ours.ms, 0.95), ours.length, planner.c_str(),
                    o.ompl_runs, ompl_solved, ompl_median, bound ? ">" : "", ratio);
      std::fflush(stdout);
    }
  }
  if (o.json) std::cout << rows.dump(2) << "\n";
}

}  // namespace

void addBenchCommands(CLI::App& app) {
  auto* b = app.add_subcommand("bench", "benchmarks (timings live here, never in tests)");
  b->require_subcommand(1);
  static BenchOmplOptions o;
  auto* om =
      b->add_subcommand("ompl", "run OMPL planners directly on the object-only problem, with our collision checking");
  addPuzzleOption(*om, o.puzzle);
  om->add_option("--problem", o.problems, "problem name(s); default: change flip dhook");
  om->add_option("--planner", o.planners, "planner name(s): RRTConnect BiTRRT BKPIECE1 KPIECE1 PRM LazyPRM RRT SBL");
  om->add_option("--time", o.time_s, "wall-time budget per run [s]")->capture_default_str();
  om->add_option("--runs", o.runs, "runs per planner and problem")->capture_default_str();
  om->add_option("--seed", o.seed, "seed of OMPL's generator")->capture_default_str();
  om->add_flag("--json", o.json, "print the summary as JSON: one object per planner and problem");
  om->add_option("--records", o.records, "append one JSON line per run to this file");
  om->callback([] { benchOmpl(o); });
  static BenchObjectOptions ob;
  auto* obj = b->add_subcommand("object",
                                "our object-level query on the roadmap beside OMPL planners, same problem and process");
  addPuzzleOption(*obj, ob.puzzle);
  obj->add_option("--store", ob.store, "roadmap store (default: grow one from the puzzle's queries.yaml, timed)");
  obj->add_option("--problem", ob.problems, "problem name(s); default: all four");
  obj->add_option("--runs", ob.runs, "our queries per problem")->capture_default_str();
  obj->add_option("--planner", ob.planners, "OMPL planner(s) to compare with")->capture_default_str();
  obj->add_option("--ompl-time", ob.ompl_time_s, "OMPL budget per run [s]")->capture_default_str();
  obj->add_option("--ompl-runs", ob.ompl_runs, "OMPL runs per planner and problem")->capture_default_str();
  obj->add_option("--seed", ob.seed, "seed of OMPL's generator")->capture_default_str();
  obj->add_flag("--json", ob.json, "print the table as JSON: one object per problem and planner");
  obj->callback([] { benchObject(ob); });
  addRobotBenchCommands(*b);
  addSolveBenchCommands(*b);
}

}  // namespace regrip::app
