// `regrip solve` and `regrip plan validate` as a user runs them: the store built
// once in the user's cache, the plan written and validated, the same seed giving
// the same plan, an unreachable problem ending with status 1 and a reason, bad
// input with status 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "app/cli_run.hpp"
#include "regrip/roadmap/store.hpp"
#include "regrip/scene/scene.hpp"

namespace {

namespace fs = std::filesystem;

/// Runs regrip with XDG_CACHE_HOME=cache (each test its own: ctest runs tests in
/// parallel); out holds stdout and stderr together.
regrip::test::CliRun run(const fs::path& cache, const std::string& args) {
  return regrip::test::runCommand("XDG_CACHE_HOME=" + cache.string() + " " + REGRIP_BINARY + " " + args + " 2>&1");
}

nlohmann::json readJson(const fs::path& f) {
  std::ifstream in(f);
  return nlohmann::json::parse(in);
}

class SolveCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = regrip::test::scratchDir("solve"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SolveCli, SolvesChangeOnAFreshCacheAndThePlanValidates) {
  const auto r = run(dir_ / "cache", "solve --problem change -o " + (dir_ / "plan.json").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("growing the roadmap"), std::string::npos) << r.out;  // built once ...
  EXPECT_NE(r.out.find("computing grasp zones"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("solved"), std::string::npos) << r.out;
  const auto v = run(dir_ / "cache", "plan validate " + (dir_ / "plan.json").string());
  EXPECT_EQ(v.status, 0) << v.out;
  // ... and reused: the second query builds nothing.
  const auto again = run(dir_ / "cache", "solve --problem change --json");
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(again.out.find("growing the roadmap"), std::string::npos) << again.out;
  const auto j = nlohmann::json::parse(again.out.substr(again.out.find('{')));
  EXPECT_EQ(j["status"], "solved");
  EXPECT_GE(j["grasp_switches"].get<int>(), 1);
  EXPECT_GE(j["grasps_tested"].get<int>(), j["grasp_switches"].get<int>());
}

TEST_F(SolveCli, TheSameSeedGivesTheSamePlan) {
  ASSERT_EQ(run(dir_ / "cache", "solve --problem flip --seed 3 -o " + (dir_ / "a.json").string()).status, 0);
  ASSERT_EQ(run(dir_ / "cache", "solve --problem flip --seed 3 -o " + (dir_ / "b.json").string()).status, 0);
  auto a = readJson(dir_ / "a.json"), b = readJson(dir_ / "b.json");
  // Everything but the measured stage times (wall clock) must be the same bytes.
  for (auto* j : {&a, &b})
    for (const char* k : {"puzzle_plan_s", "grasp_selection_s", "plan_extraction_s"}) (*j)["summary"].erase(k);
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_GT(a["points"].size(), 10u);
}

TEST_F(SolveCli, AnUnreachableProblemEndsWithStatusOneAndAReason) {
  // The bundled puzzle with the robot moved 3 m back from the card: no grasp is reachable.
  const fs::path pz = dir_ / "puzzle";
  fs::create_directories(pz);
  for (const char* f : {"scene.yaml", "problems.yaml", "queries.yaml", "grasps.yaml"})
    fs::copy(regrip::scene::bundledPuzzleDir() / f, pz / f);
  const fs::path robots = regrip::scene::bundledPuzzleDir() / ".." / ".." / "robots" / "pr2_arms";
  std::ofstream(pz / "robot.yaml") << "format: regrip-robot/1\nrobot: pr2_arms\n"
                                   << "urdf: " << (robots / "pr2_arms.urdf").string() << "\n"
                                   << "groups: " << (robots / "groups.yaml").string() << "\n"
                                   << "base_pose: {p: [0.0, 3.55, -0.69], rpy: [0.0, 0.0, -1.5707963267948966]}\n";
  // A plan file of an earlier run under the name given: a failed query must not leave
  // it there to be taken for its answer.
  const fs::path stale = dir_ / "plan.json";
  std::ofstream(stale) << "{}";
  const auto r =
      run(dir_ / "cache", "solve --puzzle " + pz.string() + " --problem change --time 60 -o " + stale.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_FALSE(fs::exists(stale)) << r.out;
  EXPECT_NE(r.out.find("not solved:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("out of reach"), std::string::npos) << r.out;  // the reason names why grasps failed
}

// Learned costs (vertex and edge) in a store: how many are non-zero.
int nonzeroCosts(const fs::path& store) {
  const auto costs = regrip::roadmap::RoadmapStore::openForReading(store).loadCosts();
  int n = 0;
  for (double c : costs.vertex) n += c > 0;
  for (double c : costs.edge) n += c > 0;
  return n;
}

TEST_F(SolveCli, CostsLearnedInAQueryPersistOnlyWithLearn) {
  // change_obstacle: the block invalidates roadmap edges, so the query bumps costs.
  const fs::path cache = dir_ / "cache";
  auto r = run(cache, "solve --problem change_obstacle --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  const fs::path store = j["store"].get<std::string>();
  EXPECT_EQ(nonzeroCosts(store), 0);  // nothing kept without --learn
  r = run(cache, "solve --problem change_obstacle --learn");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_GT(nonzeroCosts(store), 0);
  // Each source counted (docs/learning.md): the same query again (same costs, all
  // 0, so the same search) bumps once per dead end, and the solved path is
  // unbumped at the 10 evenly spaced points of QueryLoopParams::unbump_points.
  const auto events = regrip::roadmap::RoadmapStore::openForReading(store).loadCosts().events;
  EXPECT_EQ(events.dead_end_bumps, j["dead_ends"].get<long long>());
  EXPECT_EQ(events.plan_unbumps, 10);
  EXPECT_GE(events.lazy_bumps, 1);  // the block: an invalid roadmap edge at least
  EXPECT_GE(events.lazy_unbumps, 2);
}

TEST_F(SolveCli, BadInputIsStatusTwoNamingTheField) {
  auto r = run(dir_ / "cache", "solve --problem change --m 0");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--m"), std::string::npos) << r.out;
  r = run(dir_ / "cache", "solve --problem nosuch");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("nosuch"), std::string::npos) << r.out;
  r = run(dir_ / "cache", "solve --problem change --store " + (dir_ / "missing.db").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("missing.db"), std::string::npos) << r.out;
  // A store grown but without zones: refused, naming the store and the zones.
  const auto store = (dir_ / "nozones.db").string();
  ASSERT_EQ(run(dir_ / "cache", "roadmap build --store " + store).status, 0);
  r = run(dir_ / "cache", "solve --problem change --store " + store);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("nozones.db: field 'zones'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("regrip zones build"), std::string::npos) << r.out;
  r = run(dir_ / "cache", "solve --problem change --time -1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("time"), std::string::npos) << r.out;
}

// --robot FILE (another placement, docs/solve.md): a missing or malformed robot
// file is bad input naming the file, for every command that loads the robot.
TEST_F(SolveCli, ABadRobotFileIsStatusTwoNamingTheFile) {
  const std::string missing = (dir_ / "missing_robot.yaml").string();
  const auto bad = dir_ / "bad_robot.yaml";
  std::ofstream(bad) << "format: regrip-robot/1\nrobot: pr2_arms\nbase_pose: {p: [0, 0.75\n";
  for (const std::string& file : std::vector<std::string>{missing, bad.string()})
    for (const std::string& cmd : std::vector<std::string>{
             "solve --problem change", "grasps check", "zones build --store " + (dir_ / "s.db").string(),
             "bench solve --problem change --runs 1", "view -o " + (dir_ / "v.html").string(), "bench ik --poses 1"}) {
      const auto r = run(dir_ / "cache", cmd + " --robot " + file);
      EXPECT_EQ(r.status, 2) << cmd << ": " << r.out;
      EXPECT_NE(r.out.find(file), std::string::npos) << cmd << ": " << r.out;
    }
  // Nothing was built in the cache for a robot that does not load.
  EXPECT_FALSE(fs::exists(dir_ / "cache" / "regrip"));
}

}  // namespace
