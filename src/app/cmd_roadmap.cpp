// regrip roadmap build | info | costs
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "regrip/core/error.hpp"
#include "regrip/roadmap/grow_session.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"
#include "regrip/roadmap/store.hpp"
#include "regrip/scene/keyframes.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app {

namespace {

struct BuildOptions {
  std::string puzzle, queries, store, sampler = "gaussian";
  bool no_queries = false, problems = false;
  int random = 0;
  double time_s = 0;
  std::string narrow_passage;  // empty: relaxation with --problems, else none
  std::uint64_t seed = 1;
  roadmap::GrowParams grow;
};

void printRoadmapLine(const roadmap::Graph& g) {
  std::fprintf(stderr, " | roadmap %d vertices, %d edges, %d components\n", g.vertexCount(), g.edgeCount(),
               g.componentCount());
}

int build(const BuildOptions& o) {
  o.grow.validate();
  if (o.random < 0) throw InputError("", "--random", "must be >= 0");
  if (!(o.time_s >= 0) || !std::isfinite(o.time_s)) throw InputError("", "--time", "must be a number of seconds >= 0");
  const auto dir = puzzleDirOrDefault(o.puzzle);
  const scene::Puzzle pz = scene::loadPuzzle(dir);
  roadmap::GrowQueries queries;
  queries.file = o.queries.empty() ? (dir / "queries.yaml").string() : o.queries;
  queries.random = o.random;
  queries.sampler = roadmap::samplerKindFromName(o.sampler, "--sampler");
  if (!o.no_queries && (!o.queries.empty() || std::filesystem::exists(queries.file)))
    queries.chains = scene::loadQueries(queries.file);
  const auto world = pz.scene.world();
  roadmap::GrowParams grow = o.grow;
  if (o.problems) {
    // Growth from the puzzle alone (docs/roadmap.md, "Growth without an operator"):
    // each problem's start and goal is a query, in its own world, round after round
    // until every one is joined or --time is up.
    queries.problems = roadmap::problemQueries(pz);
    queries.file = pz.problems.file.string();
    queries.problem_rounds = o.time_s > 0 ? 1'000'000 : 1;
  }
  queries.time_s = o.time_s;
  grow.narrow_passage = roadmap::narrowPassageFromName(
      o.narrow_passage.empty() ? (o.problems ? "relaxation" : "none") : o.narrow_passage, "--narrow-passage");
  // --time bounds the session: each planner call may use what is left of it. A
  // relaxation plan is bounded by its collision-check budgets, so without --time its
  // guard is long (600 s) rather than the plain planner's 10 s, and the same seed grows
  // the same roadmap on a slow machine too.
  if (o.grow.planner_time_s == roadmap::GrowParams{}.planner_time_s) {
    if (o.time_s > 0)
      grow.planner_time_s = o.time_s;
    else if (grow.narrow_passage == roadmap::NarrowPassage::kRelaxation)
      grow.planner_time_s = 600;
  }
  queries.validate(world);  // the operator's keyframes and the problems, before touching the store

  roadmap::RoadmapStore store = roadmap::RoadmapStore::open(o.store, pz.scene.geometryHash(), true);
  roadmap::Graph graph = store.loadGraph(world.metric());
  roadmap::seedOmpl(std::uint32_t(o.seed));  // the one seed of the growth (roadmap/grow_session.hpp)
  InterruptGuard guard;
  const double previous = std::stod(store.metadata("build_seconds", "0"));
  const auto t0 = std::chrono::steady_clock::now();
  std::fprintf(stderr,
               "growing %s from %d vertices: %d operator queries, %zu problems, %d random (%s sampler), "
               "narrow passages: %s, seed %llu%s\n",
               o.store.c_str(), graph.vertexCount(), queries.count() - o.random - int(queries.problems.size()),
               queries.problems.size(), o.random, o.sampler.c_str(), roadmap::toString(grow.narrow_passage),
               static_cast<unsigned long long>(o.seed),
               o.time_s > 0 ? (", at most " + std::to_string(int(o.time_s)) + " s").c_str() : "");

  // On a terminal, a status line while a relaxation plan works through its levels
  // (a problem can take a minute); a log gets only the line per query below.
  int next_query = 1;
  if (isatty(fileno(stderr)))
    grow.relaxation_progress = [&](const roadmap::RelaxationProgress& p) {
      std::fprintf(stderr, "\r  query %d: relaxation at level %.3f, %d local repairs, %.1f s   ", next_query, p.level,
                   p.repairs, p.seconds);
    };
  const roadmap::GrowParams gp = grow.resolved(pz.scene.metric_length);  // as recorded: the radius used
  auto commit = [&](const roadmap::Graph& g, const roadmap::GrowStep& step) {
    const double total = previous + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::json params{{"radius", *gp.radius},
                          {"cycle_factor", gp.cycle_factor},
                          {"max_near", gp.max_near},
                          {"planner", gp.planner},
                          {"planner_time_s", gp.planner_time_s},
                          {"planner_check_budget", gp.planner_check_budget},
                          {"narrow_passage", roadmap::toString(gp.narrow_passage)}};
    store.saveGraph(g, {{"scene_name", pz.scene.name},
                        {"build_params", params.dump()},
                        {"seed", std::to_string(o.seed)},
                        {"build_seconds", std::to_string(total)},
                        {"sampler", o.sampler}});
    const auto& r = step.result;
    next_query = step.index + 1;
    if (r.relaxation && isatty(fileno(stderr))) std::fprintf(stderr, "\r%78s\r", "");
    std::fprintf(stderr, "[%3d/%3d] %-28s %-17s +%d v +%d e (%.2f s", step.index, step.total, step.label.c_str(),
                 r.how.c_str(), r.vertices_added, r.edges_added, r.seconds);
    if (r.relaxation) std::fprintf(stderr, ", %s, %d local repairs", roadmap::toString(*r.relaxation), r.repairs);
    std::fprintf(stderr, ")");
    printRoadmapLine(g);
  };
  const auto session = roadmap::growRoadmap(world, gp, graph, queries, commit, &InterruptGuard::flag());
  if (session.status == roadmap::GrowSessionStatus::kSamplerExhausted)
    std::fprintf(stderr, "sampler found no valid configuration; stopping random growth\n");
  if (o.problems) {
    std::string joined, unjoined;
    for (const auto& n : session.joined) joined += " " + n;
    for (const auto& n : session.unjoined) unjoined += " " + n;
    std::fprintf(stderr, "problems joined:%s%s%s\n", joined.empty() ? " none" : joined.c_str(),
                 unjoined.empty() ? "" : "; not joined:", unjoined.c_str());
    if (!unjoined.empty() && o.time_s == 0)
      std::fprintf(stderr, "one round without --time: run again on this store, or give --time S for more rounds\n");
  }
  if (session.status == roadmap::GrowSessionStatus::kTimeUp)
    std::fprintf(stderr, "--time %.0f s reached after %.1f s\n", o.time_s, session.seconds);
  if (session.status == roadmap::GrowSessionStatus::kCancelled) {
    std::fprintf(stderr, "interrupted: %s keeps the roadmap of the last completed query (%d of %d)\n", o.store.c_str(),
                 session.done, session.total);
    return 130;
  }
  std::printf("roadmap %s: %d vertices, %d edges, %d components (%.1f s of growth in all)\n", o.store.c_str(),
              graph.vertexCount(), graph.edgeCount(), graph.componentCount(),
              std::stod(store.metadata("build_seconds", "0")));
  return session.unjoined.empty() ? 0 : 1;  // with --problems: 1 when the roadmap does not join them all
}

nlohmann::json costsJson(const roadmap::LearnedCosts& costs) {
  auto table = [](const std::vector<double>& c) {
    const roadmap::CostSummary s = roadmap::summarize(c);
    return nlohmann::json{{"count", c.size()}, {"nonzero", s.nonzero}, {"max", s.max}, {"sum", s.sum}};
  };
  const roadmap::CostEvents& e = costs.events;
  return {{"vertex", table(costs.vertex)},
          {"edge", table(costs.edge)},
          {"events",
           {{"lazy_bumps", e.lazy_bumps},
            {"lazy_unbumps", e.lazy_unbumps},
            {"dead_end_bumps", e.dead_end_bumps},
            {"plan_unbumps", e.plan_unbumps}}}};
}

/// "vertex costs: 2 of 34 nonzero, max 0.61, sum 0.9" and the edge and event lines.
void printCosts(const roadmap::LearnedCosts& costs, const char* indent) {
  for (const auto& [what, table] : {std::pair{"vertex", &costs.vertex}, std::pair{"edge", &costs.edge}}) {
    const roadmap::CostSummary s = roadmap::summarize(*table);
    std::printf("%s%s costs: %d of %zu nonzero, max %.4g, sum %.4g\n", indent, what, s.nonzero, table->size(), s.max,
                s.sum);
  }
  const roadmap::CostEvents& e = costs.events;
  std::printf(
      "%scost events: %lld lazy-planner bumps (invalid states), %lld lazy-planner unbumps (valid paths), "
      "%lld dead-end bumps, %lld plan unbumps\n",
      indent, e.lazy_bumps, e.lazy_unbumps, e.dead_end_bumps, e.plan_unbumps);
}

void info(const std::string& file, bool json) {
  auto store = roadmap::RoadmapStore::openForReading(file);
  const auto meta = store.metadata();
  roadmap::Graph g = store.loadGraph(Metric(1.0));  // the metric does not matter for counting
  const roadmap::LearnedCosts costs = store.loadCosts();
  const auto comp = g.components();
  std::vector<int> sizes(g.componentCount(), 0);
  for (int c : comp) ++sizes[c];
  std::sort(sizes.rbegin(), sizes.rend());
  const auto zones = store.loadZones();
  if (json) {
    nlohmann::json j{{"vertices", g.vertexCount()},
                     {"edges", g.edgeCount()},
                     {"components", g.componentCount()},
                     {"component_sizes", sizes},
                     {"costs", costsJson(costs)},
                     {"zones", zones.size()},
                     {"metadata", meta}};
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("store %s\n", file.c_str());
  std::printf("  vertices %d, edges %d, connected components %d", g.vertexCount(), g.edgeCount(), g.componentCount());
  if (!sizes.empty()) {
    std::printf(" (largest:");
    for (std::size_t i = 0; i < std::min<std::size_t>(5, sizes.size()); ++i) std::printf(" %d", sizes[i]);
    std::printf(")");
  }
  std::printf("\n");
  printCosts(costs, "  ");
  std::printf("  grasp zones: %zu records\n", zones.size());
  for (const auto& [k, v] : meta) std::printf("  %-16s %s\n", k.c_str(), v.c_str());
}

/// `roadmap costs --reset`: forgets what planning learned (costs and counts), in
/// one transaction; the graph, zones and metadata stay.
void costsCommand(const std::string& file, bool reset) {
  if (!reset) throw InputError("", "--reset", "say what to do with the costs (only --reset is known)");
  auto store = roadmap::RoadmapStore::openForReading(file);
  const roadmap::LearnedCosts cleared = store.resetCosts();
  std::printf("cleared the learned costs of %s:\n", file.c_str());
  printCosts(cleared, "  ");
}

}  // namespace

void addRoadmapCommands(CLI::App& app) {
  auto* rm = app.add_subcommand(
      "roadmap", "the object roadmap: grow it (paper Algorithm 1), inspect it, forget its learned costs");
  rm->require_subcommand(1);
  static BuildOptions o;
  auto* b = rm->add_subcommand("build", "grow a roadmap store from operator queries and/or random queries (resumable)");
  addPuzzleOption(*b, o.puzzle);
  b->add_option("--queries", o.queries, "operator queries file (default: the puzzle's queries.yaml)");
  b->add_flag("--no-queries", o.no_queries, "use no operator queries (automatic growth only)");
  b->add_flag("--problems", o.problems,
              "grow from the puzzle's problems: their starts and goals are the queries, each in its own world")
      ->capture_default_str();
  b->add_option("--time", o.time_s, "wall-time limit of the growth [s]; with --problems, rounds until all join")
      ->capture_default_str();
  b->add_option("--narrow-passage", o.narrow_passage,
                "RunPlanner's narrow-passage method: none or relaxation (default: relaxation with --problems)");
  b->add_option("--random", o.random, "random queries between sampled valid configurations")->capture_default_str();
  b->add_option("--sampler", o.sampler, "sampler for random queries: uniform, gaussian, bridge")->capture_default_str();
  b->add_option("--seed", o.seed, "seed")->capture_default_str();
  b->add_option("--radius", o.grow.radius, "near-set radius r [m, metric]; default 1.2 L (0.06 for ring_card)");
  b->add_option("--cycle-factor", o.grow.cycle_factor, "useful-cycle factor K")->capture_default_str();
  b->add_option("--planner", o.grow.planner, "OMPL planner of RunPlanner")->capture_default_str();
  b->add_option("--planner-time", o.grow.planner_time_s, "wall-time guard per planner call [s]")->capture_default_str();
  b->add_option("--planner-checks", o.grow.planner_check_budget, "collision-check budget per planner call")
      ->capture_default_str();
  b->add_option("--store", o.store, "roadmap store (SQLite file; created if missing)")->required();
  b->callback([] {
    const int rc = build(o);
    if (rc != 0) std::exit(rc);
  });
  static std::string infoStore;
  static bool infoJson = false;
  auto* i = rm->add_subcommand("info", "vertices, edges, components, cost statistics, metadata of a store");
  i->add_option("--store", infoStore, "roadmap store")->required();
  i->add_flag("--json", infoJson, "print as JSON");
  i->callback([] { info(infoStore, infoJson); });
  static std::string costsStore;
  static bool costsReset = false;
  auto* c = rm->add_subcommand("costs", "the costs planning learned on a store (docs/learning.md)");
  c->add_option("--store", costsStore, "roadmap store")->required();
  c->add_flag("--reset", costsReset, "forget every learned cost and event count (keeps graph and zones)");
  c->callback([] { costsCommand(costsStore, costsReset); });
}

}  // namespace regrip::app
