// `regrip solve` and `regrip plan validate` as a user runs them: the store built
// once in the user's cache, the plan written and validated, the same seed giving
// the same plan, an unreachable problem ending with status 1 and a reason, bad
// input with status 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "app/cli_run.hpp"
#include "regrip/grasps/grasp_set.hpp"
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

// A plan is self-contained (docs/formats.md, "Plan"): one made for robot_far.yaml is
// refused by `plan validate` and `view` with the puzzle's robot.yaml, naming the plan
// file, the field and the robot file to pass, and accepted with it; a grasp set
// without a grasp the plan uses, or with one grasp fewer, is refused naming --grasps.
TEST_F(SolveCli, APlanForTheFarPlacementIsCheckedAndDrawnOnlyWithItsRobotFile) {
  const fs::path cache = dir_ / "cache";
  const std::string far = (regrip::scene::bundledPuzzleDir() / "robot_far.yaml").string();
  const std::string plan = (dir_ / "far.json").string(), html = (dir_ / "far.html").string();
  auto r = run(cache, "solve --robot " + far + " --problem change -o " + plan);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(readJson(plan)["robot"]["robot_file"], far);

  r = run(cache, "plan validate " + plan);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(plan + ": field 'robot.base_pose'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pass --robot " + far), std::string::npos) << r.out;
  r = run(cache, "plan validate --robot " + far + " " + plan);
  EXPECT_EQ(r.status, 0) << r.out;
  r = run(cache, "view --plan " + plan + " -o " + html);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(plan + ": field 'robot.base_pose'"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(html));
  r = run(cache, "view --plan " + plan + " --robot " + far + " -o " + html);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(html));

  // --grasps: the set it was made with passes ...
  const fs::path bundled = regrip::scene::bundledPuzzleDir() / "grasps.yaml";
  r = run(cache, "plan validate --robot " + far + " --grasps " + bundled.string() + " " + plan);
  EXPECT_EQ(r.status, 0) << r.out;
  // ... the set without the plan's first grasp names it, the set without a grasp it
  // does not use names the set's hash; both say to pass --grasps.
  const std::string used = readJson(plan)["grasps"][0]["id"];
  const regrip::grasps::GraspSet set = regrip::grasps::loadGraspSet(bundled);
  auto without = [&](const std::function<bool(const regrip::grasps::Grasp&)>& drop, const std::string& name) {
    regrip::grasps::GraspSet s = set;
    const auto it = std::find_if(s.grasps.begin(), s.grasps.end(), drop);
    EXPECT_NE(it, s.grasps.end());
    s.grasps.erase(it);
    const fs::path f = dir_ / name;
    regrip::grasps::writeGraspSet(s, f);
    return f.string();
  };
  const std::string no_used = without([&](const auto& g) { return g.id == used; }, "no_used.yaml");
  r = run(cache, "plan validate --robot " + far + " --grasps " + no_used + " " + plan);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(plan + ": field 'grasps[0].id'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pass --grasps"), std::string::npos) << r.out;
  std::set<std::string> ids;
  for (const auto& g : readJson(plan)["grasps"]) ids.insert(g["id"].get<std::string>());
  const std::string no_unused = without([&](const auto& g) { return !ids.count(g.id); }, "no_unused.yaml");
  r = run(cache, "view --plan " + plan + " --robot " + far + " --grasps " + no_unused + " -o " + html);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(plan + ": field 'grasp_set_hash'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pass --grasps"), std::string::npos) << r.out;
}

// --grasps FILE works as solve's on every command that loads the robot: a grasp set
// that does not load is bad input naming the file, before any store is built.
TEST_F(SolveCli, ABadGraspSetIsStatusTwoNamingTheFileOnEveryCommandThatLoadsTheRobot) {
  const auto bad = dir_ / "bad_grasps.yaml";
  std::ofstream(bad) << "format: regrip-grasps/1\nobject: ring\ngrasps: [{id: g}]\n";
  for (const std::string& cmd : std::vector<std::string>{
           "solve --problem change", "grasps check", "zones build --store " + (dir_ / "s.db").string(),
           "bench solve --problem change --runs 1", "bench table1 --runs 1", "bench table2",
           "view -o " + (dir_ / "v.html").string(), "plan identity --problem change"}) {
    const auto r = run(dir_ / "cache", cmd + " --grasps " + bad.string());
    EXPECT_EQ(r.status, 2) << cmd << ": " << r.out;
    EXPECT_NE(r.out.find(bad.string()), std::string::npos) << cmd << ": " << r.out;
  }
  EXPECT_FALSE(fs::exists(dir_ / "cache" / "regrip"));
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
