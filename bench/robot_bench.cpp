// Google Benchmark kernels of the robot and grasps layers: FK, IK (cold and
// tracking), one robot collision check, one suggestion query, one zone value.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "regrip/grasps/feasibility.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/grasps/suggestions.hpp"
#include "regrip/grasps/zones.hpp"
#include "regrip/robot/ik.hpp"
#include "regrip/scene/scene.hpp"

namespace {

using namespace regrip;

struct Fixture {
  scene::Puzzle puzzle = scene::loadPuzzle(scene::bundledPuzzleDir());
  grasps::PuzzleRobot robot = grasps::loadPuzzleRobot(puzzle);
  static const Fixture& get() {
    static const Fixture f;
    return f;
  }
  const robot::KinematicChain& chain() const { return robot.model->arm(0).chain; }
};

// Targets: FK of uniform random joint vectors (all reachable).
std::vector<std::pair<robot::ArmVector, Configuration>> targets(const robot::KinematicChain& c, int n) {
  Rng rng(42);
  std::vector<std::pair<robot::ArmVector, Configuration>> t;
  for (int i = 0; i < n; ++i) {
    const auto q = c.random(rng);
    t.push_back({q, c.pose(q)});
  }
  return t;
}

void BM_ForwardKinematics(benchmark::State& st) {
  const auto& c = Fixture::get().chain();
  const auto t = targets(c, 1024);
  std::size_t i = 0;
  for (auto _ : st) benchmark::DoNotOptimize(c.forward(t[i++ & 1023].first));
}
BENCHMARK(BM_ForwardKinematics);

void BM_ForwardKinematicsAndJacobian(benchmark::State& st) {
  const auto& c = Fixture::get().chain();
  const auto t = targets(c, 1024);
  robot::ArmJacobian J;
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(c.forward(t[i++ & 1023].first, J));
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_ForwardKinematicsAndJacobian);

void BM_WholeRobotForwardKinematics(benchmark::State& st) {
  const auto& f = Fixture::get();
  robot::Workspace ws(*f.robot.model);
  for (auto _ : st) {
    robot::updateKinematics(*f.robot.model, f.robot.X_WR, ws);
    benchmark::DoNotOptimize(ws.X_WL.data());
  }
}
BENCHMARK(BM_WholeRobotForwardKinematics);

void BM_IkCold(benchmark::State& st) {
  const auto& c = Fixture::get().chain();
  const auto t = targets(c, 1024);
  Rng rng(1);
  std::size_t i = 0, solved = 0, n = 0;
  for (auto _ : st) {
    const auto r = robot::solveIk(c, t[i++ & 1023].second, c.middle(), rng);
    solved += r.solved();
    ++n;
  }
  st.counters["success"] = double(solved) / double(n);
}
BENCHMARK(BM_IkCold);

void BM_IkTracking(benchmark::State& st) {
  // Each target 0.01 rad a joint away from the seed's joint vector.
  const auto& c = Fixture::get().chain();
  const auto t = targets(c, 1024);
  std::vector<Configuration> near;
  for (const auto& [q, X] : t) near.push_back(c.pose(c.clamp(q + robot::ArmVector::Constant(0.01))));
  std::size_t i = 0, solved = 0, n = 0;
  for (auto _ : st) {
    const std::size_t k = i++ & 1023;
    const auto r = robot::trackIk(c, near[k], t[k].first);
    solved += r.solved();
    ++n;
  }
  st.counters["success"] = double(solved) / double(n);
}
BENCHMARK(BM_IkTracking);

// One full robot collision check (self, scene, held object) with the left arm
// holding the ring at the `change` start with a feasible grasp.
void BM_RobotCollisionCheck(benchmark::State& st) {
  const auto& f = Fixture::get();
  const grasps::GraspChecker checker(f.robot.model, f.robot.X_WR, f.puzzle.scene.world(), f.robot.grasps);
  grasps::GraspWorkspace ws(checker);
  const Configuration X_WO = f.puzzle.problems.get("change").start;
  Rng rng(1);
  for (int g = 0; g < int(f.robot.grasps.grasps.size()); ++g) {
    const auto at = grasps::checkAtPose(checker, ws, 0, g, X_WO, rng);
    if (at.feasible) break;
  }
  robot::updateKinematics(*f.robot.model, f.robot.X_WR, ws.robot);
  for (auto _ : st)
    benchmark::DoNotOptimize(checker.collision().check(ws.robot, &X_WO, robot::HoldingArms::of(0)).free);
}
BENCHMARK(BM_RobotCollisionCheck);

// One suggestion query on a 300-vertex roadmap with random zones (k = 5).
void BM_SuggestionQuery(benchmark::State& st) {
  Rng rng(3);
  roadmap::Graph g{Metric(0.05)};
  for (int i = 0; i < 300; ++i) g.addVertex(rng.configuration({-0.2, -0.2, -0.1}, {0.2, 0.2, 0.2}));
  grasps::ZoneTable z(300, 2, 24);
  for (int v = 0; v < 300; ++v)
    for (int a = 0; a < 2; ++a)
      for (int k = 0; k < 24; ++k) z.set(v, a, k, rng.uniform01() < 0.5 ? 0.0 : rng.uniform(0, 0.1));
  const Configuration y = rng.configuration({-0.1, -0.1, 0}, {0.1, 0.1, 0.1});
  for (auto _ : st) benchmark::DoNotOptimize(grasps::suggestGrasps(g, z, y));
}
BENCHMARK(BM_SuggestionQuery);

// One zone value z(x, g): a feasible grasp at the `change` start, followed along
// three 2 cm edges.
void BM_ZoneValue(benchmark::State& st) {
  const auto& f = Fixture::get();
  const grasps::GraspChecker checker(f.robot.model, f.robot.X_WR, f.puzzle.scene.world(), f.robot.grasps);
  grasps::GraspWorkspace ws(checker);
  const Configuration X = f.puzzle.problems.get("change").start;
  roadmap::Graph g{f.puzzle.scene.world().metric()};
  g.addVertex(X);
  for (const Eigen::Vector3d& d :
       {Eigen::Vector3d(0, 0, 0.02), Eigen::Vector3d(0, 0.02, 0), Eigen::Vector3d(0.0, -0.01, 0.02)})
    g.addEdge(0, g.addVertex(Configuration(X.p + d, X.q)));
  int grasp = 0;
  Rng rng(1);
  for (; grasp < int(f.robot.grasps.grasps.size()); ++grasp)
    if (grasps::checkAtPose(checker, ws, 0, grasp, X, rng).feasible) break;
  for (auto _ : st) benchmark::DoNotOptimize(grasps::zoneValue(checker, ws, g, 0, 0, grasp, 7));
}
BENCHMARK(BM_ZoneValue)->Unit(benchmark::kMillisecond);

}  // namespace
