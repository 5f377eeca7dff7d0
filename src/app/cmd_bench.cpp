// regrip bench ompl | object (bench solve: cmd_bench_solve.cpp): how hard is the object-only puzzle for OMPL's
// planners? (paper section IV-B: "several minutes of searching did not provide solutions")
// `bench object --perturb N`: the same on starts and goals perturbed within their
// cages (scene/perturb.hpp), so the query cannot just retrieve the operator's chain.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "regrip/core/error.hpp"
#include "regrip/object_planning/object_query.hpp"
#include "regrip/roadmap/grow_session.hpp"
#include "regrip/roadmap/learned_costs.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"
#include "regrip/roadmap/store.hpp"
#include "regrip/scene/keyframes.hpp"
#include "regrip/scene/perturb.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app {

namespace {

struct BenchOmplOptions {
  std::string puzzle;
  std::vector<std::string> problems;  ///< empty: every problem of the puzzle's problems.yaml
  std::vector<std::string> planners{"RRTConnect"};
  double time_s = 60;
  int runs = 5;
  std::uint32_t seed = 1;
  bool json = false;
  std::string records;
};

/// The problems a bench runs: those named by --problem, else all of the puzzle's
/// (a puzzle of its own needs no --problem).
std::vector<std::string> problemsOrAll(const scene::Puzzle& pz, const std::vector<std::string>& named) {
  return named.empty() ? pz.problems.names() : named;
}

/// The --records file, opened for appending (closed when `file` is empty).
std::ofstream openRecords(const std::string& file) {
  std::ofstream rec;
  if (!file.empty()) {
    rec.open(file, std::ios::app);
    if (!rec) throw InputError(file, "", "cannot open the records file for writing");
  }
  return rec;
}

void benchOmpl(const BenchOmplOptions& o) {
  if (!(o.time_s > 0)) throw InputError("", "--time", "must be positive");
  if (o.runs < 1) throw InputError("", "--runs", "must be at least 1");
  checkPlannerNames(o.planners);
  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  roadmap::seedOmpl(o.seed);
  std::ofstream rec = openRecords(o.records);
  nlohmann::json summary = nlohmann::json::array();
  if (!o.json)
    std::printf("%-12s %-16s %5s %7s %11s %17s   (budget %g s a run; unsolved runs count as the budget)\n", "planner",
                "problem", "runs", "solved", "median_s", "collision_checks", o.time_s);
  for (const auto& name : problemsOrAll(pz, o.problems)) {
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
  std::vector<std::string> problems;  ///< empty: every problem of the puzzle's problems.yaml
  std::vector<std::string> planners{"RRTConnect"};
  int runs = 200, ompl_runs = 3;
  double ompl_time_s = 10;
  std::uint32_t seed = 1;
  bool json = false;
  // --perturb N: N perturbed (start, goal) pairs per problem instead of the
  // problem's own (scene/perturb.hpp); OMPL runs once per pair on the first
  // --ompl-pairs of them (default all).
  int perturb = 0;
  int ompl_pairs = -1;
  scene::PerturbParams perturbation;
  std::string records;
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

/// The perturbation parameters, with a bad one named by its CLI option.
void validatePerturbation(const scene::PerturbParams& p) {
  try {
    p.validate();
  } catch (const InputError& e) {
    const std::string option = e.field() == "offset_m"   ? "--offset"
                               : e.field() == "turn_rad" ? "--turn"
                               : e.field() == "tilt_rad" ? "--tilt"
                                                         : e.field();
    throw InputError("", option, e.message());
  }
}

/// Our query's outcomes over a problem's perturbed pairs (fresh costs each).
struct PerturbedOurs {
  std::vector<double> seconds;
  int solved = 0, within_budget = 0;
  std::map<std::string, int> status;  ///< ObjectPlanStatus name -> count
  /// Solved pairs whose path enters (leaves) the roadmap at the unperturbed start
  /// (goal) vertex, i.e. uses the cage test's straight motion as its join edge; the
  /// others join a nearer or better-placed vertex.
  int path_via_unperturbed_start = 0, path_via_unperturbed_goal = 0;
};

/// The roadmap vertex at X exactly, or -1.
roadmap::VertexId vertexAt(const roadmap::Graph& graph, const Configuration& X) {
  const auto v = graph.nearestK(X, 1);
  return !v.empty() && graph.metric()(graph.vertex(v[0]), X) < 1e-9 ? v[0] : -1;
}

nlohmann::json configurationJson(const Configuration& X) {
  return {{"p", {X.p.x(), X.p.y(), X.p.z()}}, {"q", {X.q.w(), X.q.x(), X.q.y(), X.q.z()}}};
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

/// What both kinds of `bench object` start from: the planner names checked, the
/// puzzle, OMPL seeded, the roadmap (--store, or grown from queries.yaml, timed).
struct BenchObjectSetup {
  scene::Puzzle puzzle;
  BenchRoadmap roadmap;
};

BenchObjectSetup setUpBenchObject(const BenchObjectOptions& o) {
  checkPlannerNames(o.planners);
  const auto dir = puzzleDirOrDefault(o.puzzle);
  scene::Puzzle pz = scene::loadPuzzle(dir);
  roadmap::seedOmpl(o.seed);
  BenchRoadmap rm = benchRoadmap(pz, dir, o.store);
  return {std::move(pz), std::move(rm)};
}

/// `bench object --perturb N`: per problem, N (start, goal) pairs perturbed within
/// their cages, our lazy query on each (fresh costs) and every OMPL planner once
/// per pair (the first --ompl-pairs), all within the same wall-time budget.
void benchPerturbed(const BenchObjectOptions& o) {
  using object_planning::ObjectPlanStatus;
  if (!(o.ompl_time_s > 0)) throw InputError("", "--ompl-time", "must be positive");
  if (o.ompl_pairs < -1) throw InputError("", "--ompl-pairs", "must not be negative");
  validatePerturbation(o.perturbation);
  const BenchObjectSetup setup = setUpBenchObject(o);
  const scene::Puzzle& pz = setup.puzzle;
  const BenchRoadmap& rm = setup.roadmap;
  const roadmap::Graph& graph = rm.graph;
  std::ofstream rec = openRecords(o.records);
  const scene::PerturbParams pp = o.perturbation.resolved(pz.scene.metric_length);
  const double budget = o.ompl_time_s;
  const int ompl_pairs = o.ompl_pairs < 0 ? o.perturb : std::min(o.ompl_pairs, o.perturb);
  nlohmann::json rows = nlohmann::json::array(), queries = nlohmann::json::array();
  if (!o.json)
    std::printf(
        "roadmap: %s: %d vertices, %d edges, built in %.2f s\n"
        "perturbation: offset in a ball of %g m, turn in +-%g rad about body axis (%g, %g, %g), tilt up to %g rad; "
        "seed %u; budget %g s a run (unsolved runs count as the budget)\n"
        "%-16s %5s %9s %9s | %-11s %5s %6s %5s %11s %11s %13s\n",
        rm.source.c_str(), graph.vertexCount(), graph.edgeCount(), rm.build_s, *pp.offset_m, pp.turn_rad,
        pp.body_axis.x(), pp.body_axis.y(), pp.body_axis.z(), pp.tilt_rad, o.seed, budget, "problem", "pairs",
        "rej_start", "rej_goal", "planner", "runs", "solved", "rate", "median_s", "mean_s", "not_joined_s/g");
  for (const auto& name : problemsOrAll(pz, o.problems)) {
    const scene::Problem& problem = pz.problems.get(name);
    const auto drawn = scene::perturbProblem(pz, problem, o.perturb, pp, o.seed);
    const int pairs = int(drawn.problems.size());
    queries.push_back({{"problem", name},
                       {"pairs", pairs},
                       {"status", scene::toString(drawn.status)},
                       {"start_draws", drawn.start.draws},
                       {"start_rejected_invalid", drawn.start.rejected_invalid},
                       {"start_rejected_motion", drawn.start.rejected_motion},
                       {"goal_draws", drawn.goal.draws},
                       {"goal_rejected_invalid", drawn.goal.rejected_invalid},
                       {"goal_rejected_motion", drawn.goal.rejected_motion}});
    const object_planning::ProblemWorlds worlds(pz, problem);  // the pairs share the obstacles
    const roadmap::VertexId start_v = vertexAt(graph, problem.start), goal_v = vertexAt(graph, problem.goal);
    auto record = [&](int pair, const std::string& planner, const std::string& status, bool solved, double s) {
      if (rec)
        rec << nlohmann::json{{"bench", "object_perturbed"},
                              {"problem", name},
                              {"pair", pair},
                              {"planner", planner},
                              {"status", status},
                              {"solved", solved},
                              {"seconds", s},
                              {"budget_s", budget},
                              {"start", configurationJson(drawn.problems[pair].start)},
                              {"goal", configurationJson(drawn.problems[pair].goal)},
                              {"seed", o.seed}}
                   .dump()
            << "\n";
    };

    PerturbedOurs ours;
    const roadmap::LearnedCosts fresh = roadmap::LearnedCosts::zeros(graph);
    for (int i = 0; i < pairs; ++i) {
      const scene::Problem& q = drawn.problems[i];
      roadmap::LearnedCosts costs = fresh;
      const auto res =
          object_planning::runObjectQuery(worlds, q, graph, costs, object_planning::LazyPlannerParams{}, false);
      ours.seconds.push_back(res.total_s);
      ours.solved += res.plan.solved();
      ours.within_budget += res.plan.solved() && res.total_s <= budget;
      ++ours.status[object_planning::toString(res.plan.status)];
      if (res.plan.solved() && !res.plan.vertices.empty()) {
        ours.path_via_unperturbed_start += res.plan.vertices.front() == start_v;
        ours.path_via_unperturbed_goal += res.plan.vertices.back() == goal_v;
      }
      record(i, "ours", object_planning::toString(res.plan.status), res.plan.solved(), res.total_s);
    }
    auto count = [&](ObjectPlanStatus s) {
      const auto it = ours.status.find(object_planning::toString(s));
      return it == ours.status.end() ? 0 : it->second;
    };
    const int not_start = count(ObjectPlanStatus::kStartNotConnected);
    const int not_goal = count(ObjectPlanStatus::kGoalNotConnected);
    rows.push_back({{"problem", name},
                    {"planner", "ours"},
                    {"runs", pairs},
                    {"solved", ours.within_budget},
                    {"solved_any_time", ours.solved},
                    {"success_rate", pairs ? double(ours.within_budget) / pairs : 0.0},
                    {"median_s", median(ours.seconds)},
                    {"mean_s", mean(ours.seconds)},
                    {"budget_s", budget},
                    {"statuses", ours.status},
                    {"start_not_connected", not_start},
                    {"goal_not_connected", not_goal},
                    {"path_via_unperturbed_start", ours.path_via_unperturbed_start},
                    {"path_via_unperturbed_goal", ours.path_via_unperturbed_goal},
                    {"unperturbed_start_is_vertex", start_v >= 0},
                    {"unperturbed_goal_is_vertex", goal_v >= 0}});
    if (!o.json)
      std::printf("%-16s %5d %9d %9d | %-11s %5d %6d %5.2f %11.6f %11.6f %7d/%d\n", name.c_str(), pairs,
                  drawn.start.rejected(), drawn.goal.rejected(), "ours", pairs, ours.within_budget,
                  pairs ? double(ours.within_budget) / pairs : 0.0, median(ours.seconds), mean(ours.seconds), not_start,
                  not_goal);
    std::fflush(stdout);

    for (const auto& planner : o.planners) {
      std::vector<double> times;
      int solved = 0;
      const int runs = std::min(ompl_pairs, pairs);
      for (int i = 0; i < runs; ++i) {
        const scene::Problem& q = drawn.problems[i];
        const auto run = roadmap::runOmplPlanner(worlds.full, q.start, q.goal, planner, budget);
        solved += run.solved;
        times.push_back(run.solved ? run.seconds : budget);
        record(i, planner, run.solved ? "solved" : "not_solved", run.solved, run.seconds);
        if (!o.json)
          std::fprintf(stderr, "  %s %s pair %d/%d: %s in %.2f s\n", planner.c_str(), name.c_str(), i + 1, runs,
                       run.solved ? "solved" : "not solved", run.seconds);
      }
      rows.push_back({{"problem", name},
                      {"planner", planner},
                      {"runs", runs},
                      {"solved", solved},
                      {"success_rate", runs ? double(solved) / runs : 0.0},
                      {"median_s", median(times)},
                      {"mean_s", mean(times)},
                      {"budget_s", budget}});
      if (!o.json)
        std::printf("%-16s %5s %9s %9s | %-11s %5d %6d %5.2f %11.3f %11.3f\n", "", "", "", "", planner.c_str(), runs,
                    solved, runs ? double(solved) / runs : 0.0, median(times), mean(times));
      std::fflush(stdout);
    }
  }
  if (o.json)
    std::cout << nlohmann::json{{"bench", "object_perturbed"},
                                {"seed", o.seed},
                                {"perturbation",
                                 {{"offset_m", *pp.offset_m},
                                  {"turn_rad", pp.turn_rad},
                                  {"tilt_rad", pp.tilt_rad},
                                  {"body_axis", {pp.body_axis.x(), pp.body_axis.y(), pp.body_axis.z()}}}},
                                {"budget_s", budget},
                                {"roadmap",
                                 {{"source", rm.source},
                                  {"vertices", graph.vertexCount()},
                                  {"edges", graph.edgeCount()},
                                  {"build_s", rm.build_s}}},
                                {"queries", queries},
                                {"rows", rows}}
                     .dump(2)
              << "\n";
}

void benchObject(const BenchObjectOptions& o) {
  if (o.perturb < 0) throw InputError("", "--perturb", "must not be negative");
  if (o.perturb > 0) return benchPerturbed(o);
  if (!o.records.empty()) throw InputError("", "--records", "only with --perturb");
  if (o.runs < 1) throw InputError("", "--runs", "must be at least 1");
  if (o.ompl_runs < 0) throw InputError("", "--ompl-runs", "must be >= 0");
  const BenchObjectSetup setup = setUpBenchObject(o);
  const scene::Puzzle& pz = setup.puzzle;
  const BenchRoadmap& rm = setup.roadmap;
  const roadmap::Graph& graph = rm.graph;
  nlohmann::json rows = nlohmann::json::array();
  if (!o.json)
    std::printf(
        "roadmap: %s: %d vertices, %d edges, built in %.2f s\n"
        "%-16s %6s %7s %11s %11s %9s | %-11s %5s %7s %10s %10s\n",
        rm.source.c_str(), graph.vertexCount(), graph.edgeCount(), rm.build_s, "problem", "runs", "solved", "median_ms",
        "p95_ms", "length", "ompl", "runs", "solved", "median_s", "ratio");
  for (const auto& name : problemsOrAll(pz, o.problems)) {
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

/// @throws InputError naming --planner for a name OMPL's support does not know.
void checkPlannerNames(const std::vector<std::string>& planners) {
  for (const auto& p : planners)
    if (std::find(roadmap::omplPlannerNames().begin(), roadmap::omplPlannerNames().end(), p) ==
        roadmap::omplPlannerNames().end())
      throw InputError("", "--planner", "unknown planner '" + p + "'");
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void addBenchCommands(CLI::App& app) {
  auto* b = app.add_subcommand("bench", "benchmarks (timings live here, never in tests)");
  b->require_subcommand(1);
  static BenchOmplOptions o;
  auto* om =
      b->add_subcommand("ompl", "run OMPL planners directly on the object-only problem, with our collision checking");
  addPuzzleOption(*om, o.puzzle);
  om->add_option("--problem", o.problems, "problem name(s); default: every problem of the puzzle");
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
  obj->add_option("--problem", ob.problems, "problem name(s); default: every problem of the puzzle");
  obj->add_option("--runs", ob.runs, "our queries per problem")->capture_default_str();
  obj->add_option("--planner", ob.planners, "OMPL planner(s) to compare with")->capture_default_str();
  obj->add_option("--ompl-time", ob.ompl_time_s, "OMPL budget per run [s]")->capture_default_str();
  obj->add_option("--ompl-runs", ob.ompl_runs, "OMPL runs per planner and problem")->capture_default_str();
  obj->add_option("--seed", ob.seed, "seed of OMPL's generator and of the perturbations")->capture_default_str();
  obj->add_flag("--json", ob.json,
                "print the table as JSON: one object per problem and planner (with --perturb: one object, "
                "docs/formats.md)");
  obj->add_option("--perturb", ob.perturb,
                  "N > 0: N (start, goal) pairs per problem perturbed within their cages instead of the problem's "
                  "own; --runs and --ompl-runs are then unused")
      ->capture_default_str();
  obj->add_option("--offset", ob.perturbation.offset_m,
                  "--perturb: radius of the position offset ball [m]; default 0.1 L (0.005 for ring_card)");
  obj->add_option("--turn", ob.perturbation.turn_rad,
                  "--perturb: turn about the object's local z (the ring's axis) up to +- [rad]")
      ->capture_default_str();
  obj->add_option("--tilt", ob.perturbation.tilt_rad, "--perturb: tilt of that axis up to [rad]")
      ->capture_default_str();
  obj->add_option("--ompl-pairs", ob.ompl_pairs, "--perturb: OMPL runs on the first this many pairs (default: all)");
  obj->add_option("--records", ob.records, "--perturb: append one JSON line per run (ours and OMPL) to this file");
  obj->callback([] { benchObject(ob); });
  addRobotBenchCommands(*b);
  addSolveBenchCommands(*b);
  addGrowthBenchCommand(*b);
}

}  // namespace regrip::app
