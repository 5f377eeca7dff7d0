// regrip roadmap build | info
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "regrip/core/error.hpp"
#include "regrip/roadmap/grow.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"
#include "regrip/roadmap/store.hpp"
#include "regrip/scene/keyframes.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app {

namespace {

struct BuildOptions {
  std::string puzzle, queries, store, sampler = "gaussian";
  bool no_queries = false;
  int random = 0;
  std::uint64_t seed = 1;
  roadmap::GrowParams grow;
};

/// Random valid configurations for automatic growth, from OMPL's valid-state
/// samplers (seeded through roadmap::seedOmpl).
class RandomQueries {
 public:
  RandomQueries(const collision::CollisionWorld& world, const std::string& kind) : si_(roadmap::makeSpaceInformation(world)) {
    namespace ob = ompl::base;
    if (kind == "uniform")
      sampler_ = std::make_shared<ob::UniformValidStateSampler>(si_.get());
    else if (kind == "gaussian") {
      auto g = std::make_shared<ob::GaussianValidStateSampler>(si_.get());
      g->setStdDev(0.01);  // a few tube radii: samples land next to the card
      sampler_ = g;
    } else if (kind == "bridge") {
      auto b = std::make_shared<ob::BridgeTestValidStateSampler>(si_.get());
      b->setStdDev(0.01);
      sampler_ = b;
    } else
      throw InputError("", "--sampler", "unknown sampler '" + kind + "' (uniform, gaussian, bridge)");
    sampler_->setNrAttempts(1000);
    state_ = si_->allocState();
  }
  ~RandomQueries() { si_->freeState(state_); }
  std::optional<Configuration> next() {
    if (!sampler_->sample(state_)) return std::nullopt;
    return roadmap::fromState(state_);
  }

 private:
  std::shared_ptr<ompl::base::SpaceInformation> si_;
  std::shared_ptr<ompl::base::ValidStateSampler> sampler_;
  ompl::base::State* state_;
};

void printRoadmapLine(const roadmap::Graph& g) {
  std::fprintf(stderr, " | roadmap %d vertices, %d edges, %d components\n", g.vertexCount(), g.edgeCount(),
               g.componentCount());
}

int build(const BuildOptions& o) {
  o.grow.validate();
  if (o.random < 0) throw InputError("", "--random", "must be >= 0");
  const auto dir = puzzleDirOrDefault(o.puzzle);
  const scene::Puzzle pz = scene::loadPuzzle(dir);
  std::vector<scene::KeyframeChain> chains;
  if (!o.no_queries) {
    const std::filesystem::path qf = o.queries.empty() ? dir / "queries.yaml" : std::filesystem::path(o.queries);
    if (!o.queries.empty() || std::filesystem::exists(qf)) chains = scene::loadQueries(qf);
  }
  const auto world = pz.scene.world();
  // Validate the operator's keyframes before touching the store.
  for (std::size_t c = 0; c < chains.size(); ++c)
    for (std::size_t k = 0; k < chains[c].frames.size(); ++k)
      if (auto rep = world.check(chains[c].frames[k]); !rep.valid)
        throw InputError(o.queries.empty() ? (dir / "queries.yaml").string() : o.queries,
                         "chains[" + std::to_string(c) + "].frames[" + std::to_string(k) + "]",
                         "keyframe of chain '" + chains[c].name + "' is invalid (" + rep.hit + ")");

  roadmap::RoadmapStore store = roadmap::RoadmapStore::open(o.store, pz.scene.geometryHash(), true);
  roadmap::Graph graph = store.loadGraph(world.metric());
  roadmap::seedOmpl(std::uint32_t(o.seed));
  roadmap::GrowParams gp = o.grow;
  gp.seed = o.seed;
  roadmap::RoadmapGrower grower(world, gp);
  InterruptGuard guard;
  const double previous = std::stod(store.metadata("build_seconds", "0"));
  const auto t0 = std::chrono::steady_clock::now();
  int queries = 0, done = 0;
  for (const auto& c : chains) queries += int(c.frames.size()) - 1;
  queries += o.random;
  std::fprintf(stderr, "growing %s from %d vertices: %d operator queries, %d random (%s sampler), seed %llu\n",
               o.store.c_str(), graph.vertexCount(), queries - o.random, o.random, o.sampler.c_str(),
               static_cast<unsigned long long>(o.seed));

  auto commit = [&](const std::string& label, const roadmap::GrowResult& r) {
    ++done;
    const double total = previous + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::json params{{"radius", gp.radius},   {"cycle_factor", gp.cycle_factor}, {"max_near", gp.max_near},
                          {"planner", gp.planner}, {"planner_time_s", gp.planner_time_s},
                          {"planner_check_budget", gp.planner_check_budget}};
    store.saveGraph(graph, {{"scene_name", pz.scene.name},
                            {"build_params", params.dump()},
                            {"seed", std::to_string(o.seed)},
                            {"build_seconds", std::to_string(total)},
                            {"sampler", o.sampler}});
    std::fprintf(stderr, "[%3d/%3d] %-28s %-17s +%d v +%d e (%.2f s)", done, queries, label.c_str(), r.how.c_str(),
                 r.vertices_added, r.edges_added, r.seconds);
    printRoadmapLine(graph);
  };
  for (const auto& c : chains)
    for (std::size_t k = 0; k + 1 < c.frames.size(); ++k) {
      const auto r = grower.grow(graph, c.frames[k], c.frames[k + 1], &InterruptGuard::flag());
      if (InterruptGuard::interrupted()) break;
      commit(c.name + " " + std::to_string(k) + "->" + std::to_string(k + 1), r);
    }
  if (o.random > 0 && !InterruptGuard::interrupted()) {
    RandomQueries sampler(world, o.sampler);
    for (int i = 0; i < o.random && !InterruptGuard::interrupted(); ++i) {
      const auto a = sampler.next(), b = sampler.next();
      if (!a || !b) {
        std::fprintf(stderr, "sampler found no valid configuration; stopping random growth\n");
        break;
      }
      const auto r = grower.grow(graph, *a, *b, &InterruptGuard::flag());
      if (InterruptGuard::interrupted()) break;
      commit("random " + std::to_string(i + 1), r);
    }
  }
  if (InterruptGuard::interrupted()) {
    std::fprintf(stderr, "interrupted: %s keeps the roadmap of the last completed query (%d of %d)\n", o.store.c_str(),
                 done, queries);
    return 130;
  }
  std::printf("roadmap %s: %d vertices, %d edges, %d components (%.1f s of growth in all)\n", o.store.c_str(),
              graph.vertexCount(), graph.edgeCount(), graph.componentCount(),
              std::stod(store.metadata("build_seconds", "0")));
  return 0;
}

void info(const std::string& file, bool json) {
  auto store = roadmap::RoadmapStore::openForReading(file);
  const auto meta = store.metadata();
  roadmap::Graph g = store.loadGraph(Metric(1.0));  // the metric does not matter for counting
  const auto comp = g.components();
  std::vector<int> sizes(g.componentCount(), 0);
  for (int c : comp) ++sizes[c];
  std::sort(sizes.rbegin(), sizes.rend());
  double cmin = 0, cmax = 0, csum = 0;
  int nonzero = 0;
  for (int v = 0; v < g.vertexCount(); ++v) {
    const double c = g.cost(v);
    cmin = v == 0 ? c : std::min(cmin, c);
    cmax = std::max(cmax, c);
    csum += c;
    nonzero += c > 0;
  }
  const auto zones = store.loadZones();
  if (json) {
    nlohmann::json j{{"vertices", g.vertexCount()},
                     {"edges", g.edgeCount()},
                     {"components", g.componentCount()},
                     {"component_sizes", sizes},
                     {"cost", {{"min", cmin}, {"max", cmax}, {"mean", g.vertexCount() ? csum / g.vertexCount() : 0.0}, {"nonzero", nonzero}}},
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
  std::printf("\n  vertex costs: min %.4g, mean %.4g, max %.4g, %d nonzero\n", cmin,
              g.vertexCount() ? csum / g.vertexCount() : 0.0, cmax, nonzero);
  std::printf("  grasp zones: %zu records\n", zones.size());
  for (const auto& [k, v] : meta) std::printf("  %-16s %s\n", k.c_str(), v.c_str());
}

}  // namespace

void addRoadmapCommands(CLI::App& app) {
  auto* rm = app.add_subcommand("roadmap", "the object roadmap: grow it (paper Algorithm 1), inspect it");
  rm->require_subcommand(1);
  static BuildOptions o;
  auto* b = rm->add_subcommand("build", "grow a roadmap store from operator queries and/or random queries (resumable)");
  addPuzzleOption(*b, o.puzzle);
  b->add_option("--queries", o.queries, "operator queries file (default: the puzzle's queries.yaml)");
  b->add_flag("--no-queries", o.no_queries, "use no operator queries (automatic growth only)");
  b->add_option("--random", o.random, "random queries between sampled valid configurations")->capture_default_str();
  b->add_option("--sampler", o.sampler, "sampler for random queries: uniform, gaussian, bridge")->capture_default_str();
  b->add_option("--seed", o.seed, "seed")->capture_default_str();
  b->add_option("--radius", o.grow.radius, "near-set radius r [m, metric]")->capture_default_str();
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
}

}  // namespace regrip::app
