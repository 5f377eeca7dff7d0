// regrip plan object
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "regrip/core/error.hpp"
#include "regrip/object_planning/object_query.hpp"
#include "regrip/plan/object_path_file.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"
#include "regrip/roadmap/store.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

namespace {

struct PlanObjectOptions {
  std::string puzzle, store, problem;
  bool learn = false, shortcut = false, json = false;
  std::uint32_t seed = 1;
  object_planning::LazyPlannerParams params;
};

int planObject(const PlanObjectOptions& o) {
  const auto t0 = Clock::now();
  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  const scene::Problem& problem = pz.problems.get(o.problem);
  scene::validateProblem(pz, problem);
  auto store = roadmap::RoadmapStore::open(o.store, pz.scene.geometryHash(), false);
  const roadmap::Graph graph = store.loadGraph(pz.scene.world().metric());
  roadmap::LearnedCosts costs = store.loadCosts();
  const double load_s = since(t0);
  auto t = Clock::now();
  const object_planning::ProblemWorlds worlds(pz, problem);
  const double setup_s = since(t);
  roadmap::seedOmpl(o.seed);
  const auto r = object_planning::runObjectQuery(worlds, problem, graph, costs, o.params, o.shortcut);
  if (o.learn) store.saveCosts(costs);  // paper Table II: costs persist across runs
  const auto& s = r.plan.stats;
  const nlohmann::json timings{{"load", load_s},       {"setup", setup_s},         {"connect", s.connect_s},
                               {"search", s.search_s}, {"validate", s.validate_s}, {"shortcut", r.shortcut_s},
                               {"query", r.total_s}};
  if (o.json) {
    nlohmann::json j{{"status", object_planning::toString(r.plan.status)},
                     {"problem", problem.name},
                     {"path", plan::toJson(r.path)},
                     {"length", r.length},
                     {"roadmap_vertices", r.plan.vertices},
                     {"candidates", s.candidates},
                     {"vertices_checked", s.vertices_checked},
                     {"edges_checked", s.edges_checked},
                     {"invalid_vertices", s.invalid_vertices},
                     {"invalid_edges", s.invalid_edges},
                     {"learned", o.learn},
                     {"timings", timings}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("problem %s on %s (%d vertices, %d edges): %s\n", problem.name.c_str(), o.store.c_str(),
                graph.vertexCount(), graph.edgeCount(), object_planning::toString(r.plan.status));
    std::printf(
        "  stages [s]: load %.4f  setup %.4f | connect %.4f  search %.4f  validate %.4f  shortcut %.4f  (query %.4f)\n",
        load_s, setup_s, s.connect_s, s.search_s, s.validate_s, r.shortcut_s, r.total_s);
    std::printf("  candidates %d, vertices checked %d (invalid %d), edges checked %d (invalid %d)\n", s.candidates,
                s.vertices_checked, s.invalid_vertices, s.edges_checked, s.invalid_edges);
    if (r.plan.solved())
      std::printf("  path: %zu waypoints, length %.4f (metric units)%s\n", r.path.size(), r.length,
                  o.learn ? "; vertex costs saved" : "");
  }
  if (!r.plan.solved()) {
    const bool atStart = r.plan.status == object_planning::ObjectPlanStatus::kStartNotConnected;
    throw InputError(pz.problems.file.string(),
                     "problems[" + std::to_string(pz.problems.indexOf(problem.name)) + (atStart ? "].start" : "].goal"),
                     "problem '" + problem.name + "': " +
                         (atStart ? "start cannot be joined to the roadmap" : "goal not reachable on this roadmap") +
                         " (" + object_planning::toString(r.plan.status) + ")");
  }
  return 0;
}

}  // namespace

void addPlanCommands(CLI::App& app) {
  auto* pl = app.add_subcommand("plan", "plan a query");
  pl->require_subcommand(1);
  static PlanObjectOptions o;
  auto* ob = pl->add_subcommand("object", "object-level plan on the roadmap: lazy shortest path with vertex costs");
  addPuzzleOption(*ob, o.puzzle);
  ob->add_option("--store", o.store, "roadmap store")->required();
  ob->add_option("--problem", o.problem, "problem name")->required();
  ob->add_flag("--learn", o.learn, "keep the vertex costs learned in this query in the store (paper Table II)");
  ob->add_flag("--shortcut", o.shortcut, "shorten the path with OMPL's simplifier (re-validated)");
  ob->add_flag("--json", o.json, "print one JSON object: status, path, length, timings, counts");
  ob->add_option("--seed", o.seed, "seed (shortcutting)")->capture_default_str();
  ob->add_option("--bump-height", o.params.bump_height,
                 "q of the cost bump [m, metric]; default 20 L (1 for ring_card)");
  ob->add_option("--bump-radius", o.params.bump_radius, "r of the cost bump [m, metric]; default 0.6 L (0.03)");
  ob->callback([] { planObject(o); });
  addPlanValidateCommand(*pl);
}

}  // namespace regrip::app
