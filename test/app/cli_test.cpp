// The regrip executable: outputs, exit statuses (2 for bad input), and stores
// that survive a killed or interrupted build.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "app/cli_run.hpp"
#include "regrip/roadmap/store.hpp"
#include "regrip/scene/scene.hpp"

namespace {

namespace fs = std::filesystem;

/// out: stdout and stderr together.
regrip::test::CliRun run(const std::string& args) {
  return regrip::test::runCommand(std::string(REGRIP_BINARY) + " " + args + " 2>&1");
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = regrip::test::scratchDir("cli");
    fs::create_directories(dir_ / "puzzle");
    for (const char* f : {"scene.yaml", "problems.yaml", "queries.yaml"})
      fs::copy(regrip::scene::bundledPuzzleDir() / f, dir_ / "puzzle" / f);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void replaceIn(const std::string& file, const std::string& from, const std::string& to) {
    std::ifstream in(dir_ / "puzzle" / file);
    std::string s{std::istreambuf_iterator<char>(in), {}};
    const auto i = s.find(from);
    ASSERT_NE(i, std::string::npos);
    s.replace(i, from.size(), to);
    std::ofstream(dir_ / "puzzle" / file) << s;
  }
  std::string puzzle() const { return "--puzzle " + (dir_ / "puzzle").string(); }
  fs::path dir_;
};

TEST_F(Cli, SceneCheckReportsEveryProblemValid) {
  const auto r = run("scene check");
  EXPECT_EQ(r.status, 0) << r.out;
  for (const char* p : {"change ", "flip ", "dhook ", "change_obstacle "})
    EXPECT_NE(r.out.find(p), std::string::npos) << p;
  EXPECT_EQ(r.out.find("INVALID"), std::string::npos);
  EXPECT_NE(r.out.find("plate_with_holes"), std::string::npos);
}

TEST_F(Cli, StartInCollisionIsExitTwoWithFileAndField) {
  replaceIn("problems.yaml", "start: {p: [-0.05, 0.0, 0.095]", "start: {p: [-0.05, 0.0, 0.0]");
  const auto r = run("scene check " + puzzle());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("problems.yaml: field 'problems[0].start'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("INVALID (card)"), std::string::npos) << r.out;
}

TEST_F(Cli, BadInputIsExitTwo) {
  replaceIn("scene.yaml", "metric_length: 0.05", "metric_length: [0.05");
  EXPECT_EQ(run("scene check " + puzzle()).status, 2);
  EXPECT_EQ(run("scene check --puzzle /nonexistent").status, 2);
  EXPECT_EQ(run("no-such-command").status, 2);
  EXPECT_EQ(run("plan object --problem change --store /nonexistent.db").status, 2);
  EXPECT_EQ(run("bench ompl --planner NoSuchPlanner --time 1 --runs 1").status, 2);
}

// Each kind of bad input the foundation issue names: exit 2, one line naming the
// file and the field.
TEST_F(Cli, EachBadInputNamesFileAndField) {
  struct Case {
    const char* file;
    const char* from;
    const char* to;
    const char* expect;  // in the message
  };
  const Case cases[] = {
      {"scene.yaml", "shape: {type: box, size: [0.06, 0.04, 0.10]}", "shape: {type: mesh, file: missing.stl}",
       "scene.yaml: field 'objects[2].shape.file': mesh file not found"},
      {"scene.yaml", "name: ring_card", "name: [ring_card", "scene.yaml: malformed YAML at line"},
      {"scene.yaml", "motion_resolution: 0.0005", "motion_resolution: 0.0005\nresolution: 1",
       "field 'resolution': unknown key"},
      {"problems.yaml", "goal:  {p: [ 0.05, 0.0, 0.095], q: [0.5, 0.5, 0.5, 0.5]}",
       "goal:  {p: [ 0.05, 0.0, 0.095], q: [0.5, 0.5, 0.5, 0.9]}", "field 'problems[0].goal.q': quaternion"},
      {"problems.yaml", "start: {p: [-0.05, 0.0, 0.095]", "start: {p: [-0.05, .nan, 0.095]",
       "field 'problems[0].start.p[1]': must be a finite number"},
      {"problems.yaml", "start: {p: [-0.05, 0.0, 0.095]", "start: {p: [-0.05, 0.0, 0.0]",
       "field 'problems[0].start': problem 'change': start is in collision with 'card'"},
  };
  for (const auto& c : cases) {
    SetUp();
    replaceIn(c.file, c.from, c.to);
    const auto r = run("scene check " + puzzle());
    EXPECT_EQ(r.status, 2) << c.expect << "\n" << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.expect << "\n" << r.out;
    EXPECT_NE(r.out.find("regrip: error: "), std::string::npos);
  }
}

TEST_F(Cli, SceneExportWritesObjFiles) {
  const auto r = run("scene export -o " + (dir_ / "out").string());
  ASSERT_EQ(r.status, 0) << r.out;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "out")) n += e.path().extension() == ".obj";
  EXPECT_EQ(n, 9);  // the scene, and each of 4 problems at start and goal
  std::ifstream in(dir_ / "out" / "change_obstacle_start.obj");
  std::string s{std::istreambuf_iterator<char>(in), {}};
  for (const char* o : {"o card", "o ridge", "o stand", "o block", "o ring"})
    EXPECT_NE(s.find(o), std::string::npos) << o;
}

// The vertices of each object ("o NAME") of an OBJ file, as bounds {min, max}.
std::map<std::string, std::pair<Eigen::Vector3d, Eigen::Vector3d>> objBounds(const fs::path& file) {
  std::map<std::string, std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  std::ifstream in(file);
  std::string line, name;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "o") {
      ls >> name;
      const double inf = std::numeric_limits<double>::infinity();
      out[name] = {Eigen::Vector3d::Constant(inf), Eigen::Vector3d::Constant(-inf)};
    } else if (tag == "v" && out.count(name)) {
      Eigen::Vector3d v;
      ls >> v.x() >> v.y() >> v.z();
      out[name].first = out[name].first.cwiseMin(v);
      out[name].second = out[name].second.cwiseMax(v);
    }
  }
  return out;
}

// --problem: scene.obj holds that problem's obstacles (change_obstacle's block, a
// 0.06 x 0.06 x 0.15 m box centred at z = 0.175), and only its start and goal are
// written; without it scene.obj is the fixed objects alone, as before.
TEST_F(Cli, SceneExportWithAProblemWritesItsObstaclesIntoTheScene) {
  const fs::path with = dir_ / "with", without = dir_ / "without";
  auto r = run("scene export --problem change_obstacle -o " + with.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto scene = objBounds(with / "scene.obj");
  ASSERT_TRUE(scene.count("block")) << r.out;
  EXPECT_TRUE(scene.count("card"));
  EXPECT_FALSE(scene.count("ring"));  // the movable object is in the start and goal files only
  const auto& [lo, hi] = scene.at("block");
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(-0.03, -0.03, 0.1), 1e-6)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(0.03, 0.03, 0.25), 1e-6)) << hi.transpose();
  EXPECT_TRUE(fs::exists(with / "change_obstacle_start.obj"));
  EXPECT_TRUE(fs::exists(with / "change_obstacle_goal.obj"));
  EXPECT_FALSE(fs::exists(with / "change_start.obj"));
  r = run("scene export -o " + without.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(objBounds(without / "scene.obj").count("block"));
  EXPECT_TRUE(objBounds(without / "change_obstacle_start.obj").count("block"));
  r = run("scene export --problem nosuch -o " + (dir_ / "bad").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("nosuch"), std::string::npos) << r.out;
}

// bench object --perturb: the JSON's schema, counts within [0, N], one record per
// run, the same queries for the same seed; no timings asserted.
TEST_F(Cli, BenchObjectPerturbedJsonAndRecords) {
  const std::string records = (dir_ / "runs.jsonl").string();
  const std::string args =
      "bench object --perturb 3 --problem change --problem change_obstacle --seed 4 --json --records " + records;
  const auto r = run(args + " --planner RRTConnect --planner BiTRRT --ompl-time 0.2");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["bench"], "object_perturbed");
  EXPECT_EQ(j["seed"], 4);
  EXPECT_DOUBLE_EQ(j["perturbation"]["offset_m"].get<double>(), 0.005);  // the documented defaults
  EXPECT_DOUBLE_EQ(j["perturbation"]["turn_rad"].get<double>(), 0.35);
  EXPECT_EQ(j["perturbation"]["body_axis"], nlohmann::json::array({0.0, 0.0, 1.0}));
  EXPECT_DOUBLE_EQ(j["budget_s"].get<double>(), 0.2);
  EXPECT_GT(j["roadmap"]["vertices"].get<int>(), 0);
  ASSERT_EQ(j["queries"].size(), 2u);
  for (const auto& q : j["queries"]) {
    EXPECT_EQ(q["pairs"], 3);
    EXPECT_EQ(q["status"], "complete");
    EXPECT_EQ(q["start_draws"].get<int>(),
              3 + q["start_rejected_invalid"].get<int>() + q["start_rejected_motion"].get<int>());
    EXPECT_EQ(q["goal_draws"].get<int>(),
              3 + q["goal_rejected_invalid"].get<int>() + q["goal_rejected_motion"].get<int>());
  }
  ASSERT_EQ(j["rows"].size(), 6u);  // 2 problems x (ours, RRTConnect, BiTRRT)
  for (const auto& row : j["rows"]) {
    EXPECT_EQ(row["runs"], 3) << row;
    const int solved = row["solved"];
    EXPECT_GE(solved, 0) << row;
    EXPECT_LE(solved, 3) << row;
    EXPECT_DOUBLE_EQ(row["success_rate"].get<double>(), solved / 3.0);
    for (const char* k : {"problem", "planner", "median_s", "mean_s", "budget_s"}) EXPECT_TRUE(row.contains(k)) << k;
    if (row["planner"] == "ours") {
      const int not_joined = row["start_not_connected"].get<int>() + row["goal_not_connected"].get<int>();
      EXPECT_LE(solved + not_joined, 3) << row;
      EXPECT_TRUE(row["unperturbed_start_is_vertex"].get<bool>()) << row;  // the operator's chains start there
    }
  }
  // One record per run: 2 problems x 3 pairs x 3 planners.
  std::ifstream in(records);
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 18u);
  for (const auto& l : lines) {
    EXPECT_EQ(l["bench"], "object_perturbed");
    EXPECT_EQ(l["start"]["p"].size(), 3u);
    EXPECT_EQ(l["goal"]["q"].size(), 4u);
  }
  // The same seed draws the same queries (OMPL left out: --ompl-pairs 0).
  fs::remove(records);
  ASSERT_EQ(run(args + " --ompl-pairs 0").status, 0);
  std::ifstream again(records);
  std::vector<nlohmann::json> ours;
  for (std::string line; std::getline(again, line);) ours.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(ours.size(), 6u);
  for (const auto& o : ours) {
    const auto first = std::find_if(lines.begin(), lines.end(), [&](const auto& l) {
      return l["planner"] == "ours" && l["problem"] == o["problem"] && l["pair"] == o["pair"];
    });
    ASSERT_NE(first, lines.end());
    EXPECT_EQ((*first)["start"], o["start"]);
    EXPECT_EQ((*first)["goal"], o["goal"]);
  }
  // Bad perturbations name their option.
  const auto neg = run("bench object --perturb 2 --offset -0.001");
  EXPECT_EQ(neg.status, 2);
  EXPECT_NE(neg.out.find("--offset"), std::string::npos) << neg.out;
  const auto turn = run("bench object --perturb 2 --turn 4");
  EXPECT_EQ(turn.status, 2);
  EXPECT_NE(turn.out.find("--turn"), std::string::npos) << turn.out;
  EXPECT_EQ(run("bench object --perturb -1").status, 2);
  EXPECT_EQ(run("bench object --records " + records).status, 2);  // records are --perturb's
}

TEST_F(Cli, BuildThenPlanObjectAsJson) {
  const std::string store = (dir_ / "rc.db").string();
  ASSERT_EQ(run("roadmap build --store " + store).status, 0);
  const auto r = run("plan object --store " + store + " --problem dhook --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "solved");
  ASSERT_GE(j["path"].size(), 2u);
  EXPECT_EQ(j["path"][0]["p"].size(), 3u);
  EXPECT_EQ(j["path"][0]["q"].size(), 4u);
  EXPECT_GT(j["length"].get<double>(), 0.0);
  for (const char* t : {"load", "setup", "connect", "search", "validate", "shortcut", "query"})
    EXPECT_TRUE(j["timings"].contains(t)) << t;
  // Running the build again grows the same store: nothing new to add. Every
  // operator query is already answered by the roadmap (Algorithm 1, step 3), so
  // every progress line reports "already connected", +0 vertices, +0 edges, and
  // the counts stay.
  const auto before = nlohmann::json::parse(run("roadmap info --json --store " + store).out);
  const auto again = run("roadmap build --store " + store);
  EXPECT_EQ(again.status, 0) << again.out;
  int lines = 0;
  for (std::size_t i = again.out.find("\n["); i != std::string::npos; i = again.out.find("\n[", i + 1)) {
    const std::string line = again.out.substr(i + 1, again.out.find('\n', i + 1) - i - 1);
    EXPECT_NE(line.find("already connected +0 v +0 e"), std::string::npos) << line;
    ++lines;
  }
  EXPECT_GT(lines, 0) << again.out;
  const auto info = nlohmann::json::parse(run("roadmap info --json --store " + store).out);
  EXPECT_EQ(info["vertices"], before["vertices"]);
  EXPECT_EQ(info["edges"], before["edges"]);
  EXPECT_EQ(info["metadata"]["scene_name"], "ring_card");
}

TEST_F(Cli, LearnPersistsCostsOnlyWhenAsked) {
  const std::string store = (dir_ / "rc.db").string();
  ASSERT_EQ(run("roadmap build --store " + store).status, 0);
  auto costSum = [&] {
    const auto c = nlohmann::json::parse(run("roadmap info --json --store " + store).out)["costs"];
    return c["vertex"]["sum"].get<double>() + c["edge"]["sum"].get<double>();
  };
  ASSERT_EQ(run("plan object --store " + store + " --problem change_obstacle").status, 0);
  EXPECT_EQ(costSum(), 0.0);  // Table I: nothing kept
  ASSERT_EQ(run("plan object --store " + store + " --problem change_obstacle --learn").status, 0);
  EXPECT_GT(costSum(), 0.0);  // Table II: the bumps around the block are kept
}

// What was learned is visible (vertex and edge statistics, the counts of each
// source of bumps) and can be forgotten; the graph stays.
TEST_F(Cli, RoadmapInfoShowsLearnedCostsAndCostsResetForgetsThem) {
  const std::string store = (dir_ / "rc.db").string();
  ASSERT_EQ(run("roadmap build --store " + store).status, 0);
  ASSERT_EQ(run("plan object --store " + store + " --problem change_obstacle --learn").status, 0);
  const auto info = [&] { return nlohmann::json::parse(run("roadmap info --json --store " + store).out); };
  const auto learned = info();
  // The block invalidates two roadmap edges of the first candidates (a bump each),
  // then a valid path unbumps around each of its vertices.
  EXPECT_GT(learned["costs"]["edge"]["nonzero"].get<int>(), 0);
  EXPECT_GT(learned["costs"]["vertex"]["max"].get<double>(), 0.0);
  EXPECT_EQ(learned["costs"]["edge"]["count"], learned["edges"]);
  EXPECT_GE(learned["costs"]["events"]["lazy_bumps"].get<int>(), 1);
  EXPECT_GE(learned["costs"]["events"]["lazy_unbumps"].get<int>(), 2);  // start ... goal: at least two vertices
  EXPECT_EQ(learned["costs"]["events"]["dead_end_bumps"], 0);           // no grasp search here
  EXPECT_EQ(learned["costs"]["events"]["plan_unbumps"], 0);
  const auto text = run("roadmap info --store " + store);
  EXPECT_NE(text.out.find("edge costs: "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("lazy-planner bumps"), std::string::npos) << text.out;

  const auto reset = run("roadmap costs --reset --store " + store);
  ASSERT_EQ(reset.status, 0) << reset.out;
  EXPECT_NE(reset.out.find("cleared the learned costs of " + store), std::string::npos) << reset.out;
  EXPECT_NE(reset.out.find(std::to_string(learned["costs"]["edge"]["nonzero"].get<int>()) + " of "), std::string::npos)
      << reset.out;
  const auto after = info();
  EXPECT_EQ(after["costs"]["vertex"]["nonzero"], 0);
  EXPECT_EQ(after["costs"]["edge"]["nonzero"], 0);
  EXPECT_EQ(after["costs"]["events"]["lazy_bumps"], 0);
  EXPECT_EQ(after["vertices"], learned["vertices"]);  // the graph stays
  EXPECT_EQ(after["edges"], learned["edges"]);

  // A file that is not a store: status 2, naming the file; nothing created.
  const std::string bogus = (dir_ / "not_a_store.db").string();
  std::ofstream(bogus) << "hello";
  const auto bad = run("roadmap costs --reset --store " + bogus);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find(bogus), std::string::npos) << bad.out;
  const auto missing = run("roadmap costs --reset --store " + (dir_ / "none.db").string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("none.db"), std::string::npos) << missing.out;
  EXPECT_FALSE(fs::exists(dir_ / "none.db"));
}

TEST_F(Cli, StoreOfAnotherSceneIsRefusedAndKept) {
  const std::string store = (dir_ / "rc.db").string();
  ASSERT_EQ(run("roadmap build --store " + store).status, 0);
  const auto size = fs::file_size(store);
  replaceIn("scene.yaml", "radius: 0.012}   # hole A", "radius: 0.013}   # hole A");
  const auto r = run("plan object " + puzzle() + " --store " + store + " --problem change");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("field 'scene_hash'"), std::string::npos) << r.out;
  EXPECT_EQ(run("roadmap build " + puzzle() + " --store " + store).status, 2);
  EXPECT_EQ(fs::file_size(store), size);
  EXPECT_EQ(run("plan object --store " + store + " --problem change").status, 0);
}

/// Starts a long roadmap build in a child process.
pid_t startBuild(const std::string& store) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int devnull = ::open("/dev/null", 1);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl(REGRIP_BINARY, REGRIP_BINARY, "roadmap", "build", "--no-queries", "--random", "100000", "--sampler",
          "uniform", "--planner-checks", "20000", "--store", store.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Polls the store until it holds `at_least` vertices: up to 3 minutes, since certified
// growth of the first problem takes 10-30 s and longer beside another test on a 2-core
// machine (a readiness wait, not a timing check: it returns as soon as they are there).
int vertexCountWhenReady(const std::string& store, int at_least) {
  for (int i = 0; i < 1800; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    try {
      if (!fs::exists(store)) continue;
      const int n = regrip::roadmap::RoadmapStore::openForReading(store).loadGraph(regrip::Metric(1)).vertexCount();
      if (n >= at_least) return n;
    } catch (const std::exception&) {
    }
  }
  return -1;
}

TEST_F(Cli, KilledBuildLeavesTheLastCommittedRoadmap) {
  const std::string store = (dir_ / "grow.db").string();
  const pid_t pid = startBuild(store);
  ASSERT_GE(vertexCountWhenReady(store, 10), 10);
  kill(pid, SIGKILL);  // mid-growth, no chance to clean up
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFSIGNALED(st));
  const auto g = regrip::roadmap::RoadmapStore::openForReading(store).loadGraph(regrip::Metric(0.05));
  EXPECT_GE(g.vertexCount(), 10);
  for (const auto& e : g.edges()) EXPECT_LT(std::max(e.a, e.b), g.vertexCount());
  // And it grows on from there.
  EXPECT_EQ(run("roadmap build --store " + store).status, 0);
}

TEST_F(Cli, InterruptedBuildStopsCleanly) {
  const std::string store = (dir_ / "grow.db").string();
  const pid_t pid = startBuild(store);
  ASSERT_GE(vertexCountWhenReady(store, 4), 4);
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 130);
  EXPECT_GE(regrip::roadmap::RoadmapStore::openForReading(store).loadGraph(regrip::Metric(0.05)).vertexCount(), 4);
}

}  // namespace

namespace {

// Growth without an operator (docs/roadmap.md, "Growth without an operator"):
// bad options name themselves; Ctrl-C during a relaxation planner call stops the
// build with the last completed problem stored; a second run resumes from it.
TEST_F(Cli, ProblemGrowthBadOptionsAreExitTwoNamingTheOption) {
  const std::string store = (dir_ / "p.db").string();
  const auto np = run("roadmap build --no-queries --problems --narrow-passage retraction --store " + store);
  EXPECT_EQ(np.status, 2);
  EXPECT_NE(np.out.find("--narrow-passage"), std::string::npos) << np.out;
  const auto t = run("roadmap build --no-queries --problems --time -5 --store " + store);
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.out.find("--time"), std::string::npos) << t.out;
  // A problem whose start is in collision is refused before anything is stored.
  replaceIn("problems.yaml", "start: {p: [-0.05, 0.0, 0.095]", "start: {p: [-0.05, 0.0, 0.0]");
  const auto bad = run("roadmap build --no-queries --problems " + puzzle() + " --store " + store);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("problems.change.start"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(store));
}

TEST_F(Cli, InterruptedProblemGrowthKeepsTheJoinedProblemsAndResumes) {
  const std::string store = (dir_ / "p.db").string();
  const pid_t pid = fork();
  if (pid == 0) {
    const int devnull = ::open("/dev/null", 1);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl(REGRIP_BINARY, REGRIP_BINARY, "roadmap", "build", "--no-queries", "--problems", "--time", "600", "--store",
          store.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // The first problem (change) committed: its start, goal and the passage between.
  const int first = vertexCountWhenReady(store, 3);
  ASSERT_GE(first, 3);
  kill(pid, SIGINT);  // most likely inside the second problem's relaxation
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 130);
  const auto g = regrip::roadmap::RoadmapStore::openForReading(store).loadGraph(regrip::Metric(0.05));
  EXPECT_GE(g.vertexCount(), first);
  // Resumed with a second's budget: change is already joined, the rest is not.
  const auto again = run("roadmap build --no-queries --problems --time 1 --store " + store);
  const auto at = again.out.find("] problem change ");
  ASSERT_NE(at, std::string::npos) << again.out;
  const std::string line = again.out.substr(at, again.out.find('\n', at) - at);
  EXPECT_NE(line.find("already connected +0 v +0 e"), std::string::npos) << line;
  EXPECT_NE(again.out.find("not joined:"), std::string::npos) << again.out;
  EXPECT_EQ(again.status, 1) << again.out;
}

}  // namespace
