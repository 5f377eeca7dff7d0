// Kernels of the object level: the metric, one collision check of the ring against
// the card (hooked: near contact; free: far), one motion check, one lazy query.
#include <benchmark/benchmark.h>

#include "regrip/core/interpolation.hpp"
#include "regrip/core/rng.hpp"
#include "regrip/object_planning/lazy_planner.hpp"
#include "regrip/roadmap/grow_session.hpp"
#include "regrip/scene/keyframes.hpp"
#include "regrip/scene/ring_card.hpp"

namespace {

using namespace regrip;

const scene::Puzzle& puzzle() {
  static const scene::Puzzle p = scene::loadPuzzle(scene::bundledPuzzleDir());
  return p;
}

void BM_Metric(benchmark::State& st) {
  Rng rng(1);
  const Metric d(0.05);
  const auto a = rng.configuration(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  const auto b = rng.configuration(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  for (auto _ : st) benchmark::DoNotOptimize(d(a, b));
}
BENCHMARK(BM_Metric);

void BM_RingCardCheckHooked(benchmark::State& st) {
  const auto w = puzzle().scene.world();
  const auto X = puzzle().problems.get("change").start;
  for (auto _ : st) benchmark::DoNotOptimize(w.isValid(X));
}
BENCHMARK(BM_RingCardCheckHooked);

void BM_RingCardCheckFree(benchmark::State& st) {
  const auto w = puzzle().scene.world();
  Configuration X = puzzle().problems.get("change").start;
  X.p.z() += 0.2;
  for (auto _ : st) benchmark::DoNotOptimize(w.isValid(X));
}
BENCHMARK(BM_RingCardCheckFree);

void BM_GapSlideMotionCheck(benchmark::State& st) {
  const auto w = puzzle().scene.world();
  const auto chains = scene::ringCardChains(puzzle());
  const auto& slide = chains[1];  // change_slide: 10 cm through the gap, 200 steps
  for (auto _ : st) benchmark::DoNotOptimize(w.isMotionValid(slide.frames[1], slide.frames[2]));
}
BENCHMARK(BM_GapSlideMotionCheck)->Unit(benchmark::kMicrosecond);

void BM_LazyQueryChange(benchmark::State& st) {
  const auto w = puzzle().scene.world();
  roadmap::Graph g(w.metric());
  roadmap::GrowQueries queries;
  queries.file = (scene::bundledPuzzleDir() / "queries.yaml").string();
  queries.chains = scene::loadQueries(queries.file);
  roadmap::growRoadmap(w, {}, g, queries);
  const auto& p = puzzle().problems.get("change");
  const auto obstacles = puzzle().scene.obstacleWorld(p.obstacles);
  const object_planning::WorldOracle ro(obstacles), qo(w);
  const object_planning::LazyPlanner planner;
  const roadmap::LearnedCosts fresh = roadmap::LearnedCosts::zeros(g);
  for (auto _ : st) {
    roadmap::LearnedCosts costs = fresh;  // the graph is shared read-only; only the costs are per query
    benchmark::DoNotOptimize(planner.plan(g, costs, ro, qo, p.start, p.goal));
  }
}
BENCHMARK(BM_LazyQueryChange)->Unit(benchmark::kMicrosecond);

}  // namespace
