#include "regrip/manipulation/store_setup.hpp"

#include <cstdlib>

#include "regrip/core/error.hpp"
#include "regrip/core/hash.hpp"
#include "regrip/grasps/zone_store.hpp"
#include "regrip/ompl_support/seed.hpp"
#include "regrip/roadmap/grow_session.hpp"
#include "regrip/scene/keyframes.hpp"

namespace regrip::manipulation {

namespace {
// The same file however it is named (relative, through "..", a symbolic link).
std::filesystem::path identity(const std::filesystem::path& file) {
  std::error_code ec;
  const auto c = std::filesystem::weakly_canonical(std::filesystem::absolute(file), ec);
  return ec ? std::filesystem::absolute(file).lexically_normal() : c;
}
}  // namespace

std::filesystem::path defaultStorePath(const scene::Puzzle& puzzle, const std::filesystem::path& robot_file) {
  std::filesystem::path cache;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    cache = x;
  else if (const char* h = std::getenv("HOME"); h && *h)
    cache = std::filesystem::path(h) / ".cache";
  else
    cache = ".cache";
  std::string name = puzzle.scene.name + "-" + puzzle.scene.geometryHash();
  // The puzzle's own robot keeps the name stores had before robot files could be
  // chosen (existing caches stay in use).
  if (!robot_file.empty() && identity(robot_file) != identity(puzzle.dir / "robot.yaml")) {
    const std::string id = Fnv1a().add(identity(robot_file).string()).hex();
    name.append("-").append(robot_file.stem().string()).append("-").append(id, 0, 8);
  }
  return cache / "regrip" / (name + ".db");
}

std::filesystem::path defaultStorePath(const scene::Puzzle& puzzle, const grasps::PuzzleRobot& robot) {
  std::filesystem::path file = defaultStorePath(puzzle, robot.file);
  std::error_code ec;
  // The robot file's own grasp set keeps the robot file's store; another (--grasps) gets its own.
  if (std::filesystem::equivalent(robot.grasps.file, robot.default_grasps, ec)) return file;
  file.replace_filename(file.stem().string() + "-zones-" + grasps::zoneInputsHash(robot) + ".db");
  return file;
}

StoreSetupStatus prepareStore(const scene::Puzzle& puzzle, const grasps::PuzzleRobot& robot,
                              const std::filesystem::path& file, std::uint64_t seed, const SetupReport& report,
                              const std::atomic<bool>* cancel) {
  std::filesystem::create_directories(file.parent_path().empty() ? "." : file.parent_path());
  auto store = roadmap::RoadmapStore::open(file, puzzle.scene.geometryHash(), true);
  const auto world = puzzle.scene.world();
  roadmap::Graph graph = store.loadGraph(world.metric());
  if (graph.vertexCount() == 0 || store.metadata("growth_complete") != "1") {
    roadmap::GrowQueries queries;
    queries.file = (puzzle.dir / "queries.yaml").string();
    queries.chains = scene::loadQueries(puzzle.dir / "queries.yaml");
    ompl_support::seedOmpl(std::uint32_t(seed));
    if (report) report("growing the roadmap of " + file.string() + " from " + queries.file + " (once)");
    const auto r = roadmap::growRoadmap(
        world, roadmap::GrowParams{}, graph, queries,
        [&](const roadmap::Graph& g, const roadmap::GrowStep& step) {
          store.saveGraph(g, {{"scene_name", puzzle.scene.name}, {"seed", std::to_string(seed)}});
          if (report)
            report("  [" + std::to_string(step.index) + "/" + std::to_string(step.total) + "] " + step.label + ": " +
                   step.result.how + " | " + std::to_string(g.vertexCount()) + " vertices");
        },
        cancel);
    if (r.status == roadmap::GrowSessionStatus::kCancelled) return StoreSetupStatus::kCancelled;
    store.saveGraph(graph, {{"growth_complete", "1"}});
  }
  const grasps::GraspChecker checker(robot.model, robot.X_WR, puzzle.scene.world(), robot.grasps);
  const std::string hash = grasps::zoneInputsHash(robot);
  const auto plan = grasps::planZoneBuild(store, graph.vertexCount(), hash, false);
  if (plan.reason != grasps::ZoneBuildPlan::Reason::kUpToDate) {
    if (report) report("computing grasp zones for " + std::to_string(plan.vertices.size()) + " vertices (once)");
    const auto z = grasps::buildZones(
        store, checker, graph, hash, false, {},
        [&](std::size_t done, std::size_t total) {
          if (report) report("  zones " + std::to_string(done) + "/" + std::to_string(total) + " vertices");
        },
        cancel);
    if (z.status == grasps::ZoneBuildResult::Status::kCancelled) return StoreSetupStatus::kCancelled;
  }
  return StoreSetupStatus::kReady;
}

QueryStore loadQueryStore(const roadmap::RoadmapStore& store, const scene::Puzzle& puzzle,
                          const grasps::PuzzleRobot& robot) {
  roadmap::Graph graph = store.loadGraph(Metric(puzzle.scene.metric_length));
  roadmap::LearnedCosts costs = store.loadCosts();
  costs.resizeFor(graph);
  const auto plan = grasps::planZoneBuild(store, graph.vertexCount(), grasps::zoneInputsHash(robot), false);
  if (plan.reason != grasps::ZoneBuildPlan::Reason::kUpToDate)
    throw InputError(
        store.file().string(), "zones",
        std::string("grasp zones are ") +
            (plan.everyVertex() ? "missing or computed for another robot or grasp set"
                                : "out of date for " + std::to_string(plan.vertices.size()) + " vertices") +
            ": run `regrip zones build --store " + store.file().string() + "`");
  const int arms = int(robot.model->arms().size()), ngrasps = int(robot.grasps.grasps.size());
  grasps::ZoneTable zones = grasps::ZoneTable::fromRecords(store.loadZones(), graph.vertexCount(), arms, ngrasps);
  return {std::move(graph), std::move(costs), std::move(zones)};
}

}  // namespace regrip::manipulation
