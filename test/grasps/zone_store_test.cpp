// The zone store's staleness rule (docs/robot.md, "Zones in the store"): the inputs
// hash covers the groups file, the URDF's meshes and the parameters; a changed input
// recomputes every vertex, an unchanged one nothing.
#include "regrip/grasps/zone_store.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "fixture.hpp"

namespace regrip::grasps {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

std::string readText(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
void writeText(const fs::path& f, const std::string& s) { std::ofstream(f) << s; }

class ZoneStore : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("regrip_zone_store_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    // A copy of the puzzle and of its robot, laid out as in data/ (robot.yaml names
    // ../../robots/pr2_arms/...).
    fs::create_directories(dir_ / "puzzles");
    fs::create_directories(dir_ / "robots");
    fs::copy(test::repoData() / "puzzles" / "ring_card", dir_ / "puzzles" / "ring_card", fs::copy_options::recursive);
    fs::copy(test::repoData() / "robots" / "pr2_arms", dir_ / "robots" / "pr2_arms", fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }

  struct Loaded {
    scene::Puzzle puzzle;
    PuzzleRobot robot;
  };
  Loaded load() const {
    Loaded l{scene::loadPuzzle(dir_ / "puzzles" / "ring_card"), {}};
    l.robot = loadPuzzleRobot(l.puzzle);
    l.robot.grasps = test::subset(l.robot.grasps, {"aligned_194"});  // one grasp: a quick build
    return l;
  }
  // Two vertices and an edge: aligned_194 15 cm in front of the card, and 3 cm higher.
  static roadmap::Graph graph(const GraspSet& set) {
    Eigen::Matrix3d R;
    R.col(0) = Vector3d(0, -1, 0);
    R.col(1) = Vector3d(0, 0, 1);
    R.col(2) = R.col(0).cross(R.col(1));
    const Configuration X0 =
        Configuration(Vector3d(0, 0.15, 0), Eigen::Quaterniond(R)) * set.grasps[0].grasp_pose.inverse();
    roadmap::Graph g{Metric(0.05)};
    g.addVertex(X0);
    g.addVertex(Configuration(X0.p + Vector3d(0, 0, 0.03), X0.q));
    g.addEdge(0, 1);
    return g;
  }
  fs::path dir_;
};

TEST_F(ZoneStore, ChangingAnArmsHomeInTheGroupsFileRecomputesEveryVertex) {
  Loaded a = load();
  const roadmap::Graph g = graph(a.robot.grasps);
  const fs::path file = dir_ / "store.sqlite";
  auto store = roadmap::RoadmapStore::open(file, a.puzzle.scene.geometryHash(), true);
  store.saveGraph(g);
  const GraspChecker checker_a(a.robot.model, a.robot.X_WR, a.puzzle.scene.world(), a.robot.grasps);
  const std::string hash_a = zoneInputsHash(a.robot);
  const ZoneBuildResult first = buildZones(store, checker_a, g, hash_a, false);
  EXPECT_EQ(first.status, ZoneBuildResult::Status::kBuilt);
  EXPECT_EQ(first.plan.reason, ZoneBuildPlan::Reason::kInputsChanged);  // no zones yet
  EXPECT_EQ(first.vertices_done, 2u);
  EXPECT_EQ(first.records, 2u * 2);  // 2 vertices x 2 arms x 1 grasp
  // Nothing changed: nothing to do.
  const ZoneBuildResult again = buildZones(store, checker_a, g, hash_a, false);
  EXPECT_EQ(again.status, ZoneBuildResult::Status::kUpToDate);
  EXPECT_TRUE(again.plan.vertices.empty());

  // The left arm's home moved in groups.yaml (nothing else changes).
  const fs::path groups = dir_ / "robots" / "pr2_arms" / "groups.yaml";
  const std::string text = readText(groups);
  const std::string moved = std::regex_replace(text, std::regex(R"(home: \[1\.5, -0\.4)"), "home: [1.4, -0.4",
                                               std::regex_constants::format_first_only);
  ASSERT_NE(moved, text);
  writeText(groups, moved);
  Loaded b = load();
  ASSERT_NE(b.robot.model->arm(0).home[0], a.robot.model->arm(0).home[0]);
  const std::string hash_b = zoneInputsHash(b.robot);
  EXPECT_NE(hash_b, hash_a);
  const ZoneBuildPlan plan = planZoneBuild(store, g.vertexCount(), hash_b, false);
  EXPECT_EQ(plan.reason, ZoneBuildPlan::Reason::kInputsChanged);
  EXPECT_EQ(plan.vertices, (std::vector<roadmap::VertexId>{0, 1}));
  const GraspChecker checker_b(b.robot.model, b.robot.X_WR, b.puzzle.scene.world(), b.robot.grasps);
  const ZoneBuildResult rebuilt = buildZones(store, checker_b, g, hash_b, false);
  EXPECT_EQ(rebuilt.status, ZoneBuildResult::Status::kBuilt);
  EXPECT_EQ(rebuilt.vertices_done, 2u);
  EXPECT_EQ(store.metadata(kZoneInputsKey), hash_b);
  EXPECT_EQ(buildZones(store, checker_b, g, hash_b, false).status, ZoneBuildResult::Status::kUpToDate);
  // --all recomputes whatever the hash says.
  EXPECT_EQ(planZoneBuild(store, g.vertexCount(), hash_b, true).reason, ZoneBuildPlan::Reason::kAll);
}

TEST_F(ZoneStore, TheInputsHashCoversEveryInput) {
  const Loaded a = load();
  const std::string h = zoneInputsHash(a.robot);
  EXPECT_EQ(zoneInputsHash(a.robot), h);  // a function of the inputs alone
  EXPECT_EQ(h.size(), 16u);
  // The URDF's text.
  const fs::path urdf = dir_ / "robots" / "pr2_arms" / "pr2_arms.urdf";
  const std::string u = readText(urdf);
  writeText(urdf, u + "\n<!-- changed -->\n");
  EXPECT_NE(zoneInputsHash(a.robot), h);
  writeText(urdf, u);
  EXPECT_EQ(zoneInputsHash(a.robot), h);
  // robot.yaml (the robot's pose).
  const fs::path ry = dir_ / "puzzles" / "ring_card" / "robot.yaml";
  const std::string y = readText(ry);
  writeText(ry, y + "\n# changed\n");
  EXPECT_NE(zoneInputsHash(a.robot), h);
  writeText(ry, y);
  // The grasp set, the feasibility parameters, the zone seed (not the thread count).
  PuzzleRobot other = a.robot;
  other.grasps.grasps[0].opening += 0.001;
  EXPECT_NE(zoneInputsHash(other), h);
  FeasibilityParams fp;
  fp.collision_free_attempts += 1;
  EXPECT_NE(zoneInputsHash(a.robot, fp), h);
  ZoneParams zp;
  zp.seed = 2;
  EXPECT_NE(zoneInputsHash(a.robot, {}, zp), h);
  zp = {};
  zp.threads = 3;
  EXPECT_EQ(zoneInputsHash(a.robot, {}, zp), h);
}

TEST(ZoneStoreMeshes, TheInputsHashCoversTheUrdfsMeshFiles) {
  // The test arm names its meshes by package:// and by a relative path.
  const fs::path src = fs::path(REGRIP_TEST_DATA) / "robot" / "ros_pkg";
  const fs::path dir = fs::temp_directory_path() / ("regrip_zone_meshes_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(src, dir / "ros_pkg", fs::copy_options::recursive);
  const fs::path pkg = dir / "ros_pkg" / "test_arm_description";
  PuzzleRobot pr;
  pr.file = pkg / "config" / "groups.yaml";
  robot::LoadOptions opts;
  opts.package_path = {dir / "ros_pkg"};
  pr.model = robot::RobotModel::load(pkg / "urdf" / "test_arm.urdf", pkg / "config" / "groups.yaml", opts);
  ASSERT_FALSE(pr.model->meshFiles().empty());
  for (const auto& m : pr.model->meshFiles()) EXPECT_TRUE(fs::exists(m)) << m;
  EXPECT_EQ(pr.model->groupsFile(), pkg / "config" / "groups.yaml");
  const std::string h = zoneInputsHash(pr);
  const fs::path mesh = pr.model->meshFiles().front();
  { std::ofstream(mesh, std::ios::app) << " "; }
  EXPECT_NE(zoneInputsHash(pr), h);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace regrip::grasps
