// regrip bench growth: growth without an operator (docs/roadmap.md, "Growth without
// an operator") beside OMPL's planners, in one run (docs/benchmarks.md, section 14).
//
// For each seed, a roadmap is grown from nothing with the puzzle's problems as the
// only queries (roadmap::growRoadmap, the relaxation method behind RunPlanner) until
// every problem is joined or --time is up; then every problem is planned on it by
// the object-level query (object_planning::runObjectQuery, the judge of "solved").
// Then OMPL's planners run on each problem with the same wall time per run: by
// default the growths' median time to join every problem -- the time our growth
// needed for all of them, given to each planner for each problem alone.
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
#include "regrip/scene/scene.hpp"

namespace regrip::app {

namespace {

struct BenchGrowthOptions {
  std::string puzzle;
  int seeds = 5;
  std::uint32_t first_seed = 1;
  double time_s = 600;  ///< growth limit per seed
  std::vector<std::string> planners{"RRTConnect", "BiTRRT", "KPIECE1", "PRM"};
  double ompl_time_s = 0;  ///< 0: the growths' median time to join every problem
  int ompl_runs = 5;
  bool json = false;
  std::string records;
};

void benchGrowth(const BenchGrowthOptions& o) {
  if (o.seeds < 1) throw InputError("", "--seeds", "must be at least 1");
  if (!(o.time_s > 0) || !std::isfinite(o.time_s)) throw InputError("", "--time", "must be a positive number");
  if (!(o.ompl_time_s >= 0) || !std::isfinite(o.ompl_time_s))
    throw InputError("", "--ompl-time", "must be a number >= 0");
  if (o.ompl_runs < 0) throw InputError("", "--ompl-runs", "must be >= 0");
  checkPlannerNames(o.planners);
  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  for (const auto& p : pz.problems.problems) scene::validateProblem(pz, p);
  const auto world = pz.scene.world();
  std::vector<std::unique_ptr<object_planning::ProblemWorlds>> worlds;
  roadmap::GrowQueries queries;
  queries.file = pz.problems.file.string();
  queries.problems = roadmap::problemQueries(pz);
  for (const auto& p : pz.problems.problems) worlds.push_back(std::make_unique<object_planning::ProblemWorlds>(pz, p));
  queries.problem_rounds = 1'000'000;
  queries.time_s = o.time_s;
  roadmap::GrowParams params;
  params.narrow_passage = roadmap::NarrowPassage::kRelaxation;
  params.planner_time_s = o.time_s;
  std::ofstream rec;
  if (!o.records.empty()) {
    rec.open(o.records, std::ios::app);
    if (!rec) throw InputError(o.records, "", "cannot open the records file for writing");
  }
  const std::size_t np = pz.problems.problems.size();

  // Our growth, seed by seed.
  nlohmann::json growth = nlohmann::json::array();
  std::vector<double> all_joined_s;
  std::vector<int> solved_by_problem(np, 0);
  int seeds_all = 0;
  for (int k = 0; k < o.seeds; ++k) {
    const std::uint32_t seed = o.first_seed + std::uint32_t(k);
    roadmap::seedOmpl(seed);
    roadmap::Graph graph(world.metric());
    const auto session = roadmap::growRoadmap(world, params, graph, queries);
    const bool all = session.unjoined.empty();
    // The judge: the object-level query of `regrip plan object`, on a fresh copy of
    // the costs, in each problem's own world.
    std::vector<bool> solved(np);
    for (std::size_t i = 0; i < np; ++i) {
      roadmap::LearnedCosts costs = roadmap::LearnedCosts::zeros(graph);
      solved[i] = object_planning::runObjectQuery(*worlds[i], pz.problems.problems[i], graph, costs,
                                                  object_planning::LazyPlannerParams{}, false)
                      .plan.solved();
      solved_by_problem[i] += solved[i];
    }
    const bool all_solved = std::all_of(solved.begin(), solved.end(), [](bool b) { return b; });
    if (all && all_solved) {
      ++seeds_all;
      all_joined_s.push_back(session.seconds);
    }
    nlohmann::json row{{"seed", seed},
                       {"seconds", session.seconds},
                       {"all_solved", all && all_solved},
                       {"vertices", graph.vertexCount()},
                       {"edges", graph.edgeCount()},
                       {"components", graph.componentCount()},
                       {"queries", session.done}};
    for (std::size_t i = 0; i < np; ++i) row["solved"][pz.problems.problems[i].name] = bool(solved[i]);
    growth.push_back(row);
    if (rec) {
      nlohmann::json line{{"bench", "growth"}, {"planner", "ours"}, {"puzzle", pz.scene.name}};
      line.update(row);
      rec << line.dump() << "\n";
    }
    std::fprintf(stderr, "  growth seed %u: %s in %.1f s, %d vertices, %d edges, %d queries\n", seed,
                 all && all_solved ? "every problem solved" : "NOT every problem solved", session.seconds,
                 graph.vertexCount(), graph.edgeCount(), session.done);
  }
  // Unsolved seeds count at the limit in the median and the spread.
  std::vector<double> times = all_joined_s;
  for (int k = seeds_all; k < o.seeds; ++k) times.push_back(o.time_s);
  const double med = median(times);
  const double lo = *std::min_element(times.begin(), times.end()), hi = *std::max_element(times.begin(), times.end());
  const double ompl_time = o.ompl_time_s > 0 ? o.ompl_time_s : std::max(1.0, std::ceil(med));

  // OMPL's planners, each problem alone, the same wall time per run.
  nlohmann::json ompl = nlohmann::json::array();
  roadmap::seedOmpl(o.first_seed);
  for (const auto& planner : o.ompl_runs > 0 ? o.planners : std::vector<std::string>{})
    for (std::size_t i = 0; i < np; ++i) {
      const scene::Problem& problem = pz.problems.problems[i];
      std::vector<double> t;
      int solved = 0;
      for (int r = 0; r < o.ompl_runs; ++r) {
        const auto run = roadmap::runOmplPlanner(worlds[i]->full, problem.start, problem.goal, planner, ompl_time);
        solved += run.solved;
        t.push_back(run.solved ? run.seconds : ompl_time);
        std::fprintf(stderr, "  %s %s run %d/%d: %s in %.2f s\n", planner.c_str(), problem.name.c_str(), r + 1,
                     o.ompl_runs, run.solved ? "solved" : "not solved", run.seconds);
        if (rec)
          rec << nlohmann::json{{"bench", "growth"},
                                {"planner", planner},
                                {"puzzle", pz.scene.name},
                                {"problem", problem.name},
                                {"run", r},
                                {"solved", run.solved},
                                {"seconds", run.seconds},
                                {"budget_s", ompl_time}}
                     .dump()
              << "\n";
      }
      ompl.push_back({{"planner", planner},
                      {"problem", problem.name},
                      {"runs", o.ompl_runs},
                      {"solved", solved},
                      {"median_s", median(t)},
                      {"budget_s", ompl_time}});
    }

  if (o.json) {
    std::cout << nlohmann::json{{"puzzle", pz.scene.name},
                                {"growth", growth},
                                {"growth_median_s", med},
                                {"growth_min_s", lo},
                                {"growth_max_s", hi},
                                {"seeds_all_solved", seeds_all},
                                {"ompl", ompl}}
                     .dump(2)
              << "\n";
    return;
  }
  std::printf("puzzle %s: growth without an operator, %d seeds (limit %.0f s each)\n", pz.scene.name.c_str(), o.seeds,
              o.time_s);
  std::printf("  every problem solved: %d of %d seeds; time to that: median %.1f s, min %.1f s, max %.1f s%s\n",
              seeds_all, o.seeds, med, lo, hi, seeds_all < o.seeds ? " (unsolved seeds at the limit)" : "");
  std::printf("  %-8s %9s %9s %6s %6s\n", "seed", "seconds", "vertices", "edges", "all");
  for (const auto& r : growth)
    std::printf("  %-8u %9.1f %9d %6d %6s\n", r["seed"].get<unsigned>(), r["seconds"].get<double>(),
                r["vertices"].get<int>(), r["edges"].get<int>(), r["all_solved"].get<bool>() ? "yes" : "no");
  std::printf("  %-16s %s\n", "problem", "solved on the grown roadmap (seeds)");
  for (std::size_t i = 0; i < np; ++i)
    std::printf("  %-16s %d/%d\n", pz.problems.problems[i].name.c_str(), solved_by_problem[i], o.seeds);
  if (!ompl.empty()) {
    std::printf("OMPL planners, each problem alone, %.0f s a run (unsolved runs count as the budget):\n", ompl_time);
    std::printf("  %-12s %-16s %7s %10s\n", "planner", "problem", "solved", "median_s");
    for (const auto& r : ompl)
      std::printf("  %-12s %-16s %3d/%-3d %10.2f\n", r["planner"].get<std::string>().c_str(),
                  r["problem"].get<std::string>().c_str(), r["solved"].get<int>(), r["runs"].get<int>(),
                  r["median_s"].get<double>());
  }
}

}  // namespace

void addGrowthBenchCommand(CLI::App& bench) {
  static BenchGrowthOptions o;
  auto* g = bench.add_subcommand(
      "growth", "growth without an operator (every problem from nothing, 5 seeds) beside OMPL planners, one run");
  addPuzzleOption(*g, o.puzzle);
  g->add_option("--seeds", o.seeds, "growths, seeds --first-seed, --first-seed + 1, ...")->capture_default_str();
  g->add_option("--first-seed", o.first_seed, "seed of the first growth (and of the OMPL runs)")->capture_default_str();
  g->add_option("--time", o.time_s, "growth limit per seed [s]")->capture_default_str();
  g->add_option("--planner", o.planners, "OMPL planner(s) to compare with")->capture_default_str();
  g->add_option("--ompl-time", o.ompl_time_s,
                "OMPL budget per run [s]; default: the growths' median time to solve every problem");
  g->add_option("--ompl-runs", o.ompl_runs, "OMPL runs per planner and problem (0: none)")->capture_default_str();
  g->add_flag("--json", o.json, "print the result as JSON");
  g->add_option("--records", o.records, "append one JSON line per growth and per OMPL run to this file");
  g->callback([] { benchGrowth(o); });
}

}  // namespace regrip::app
