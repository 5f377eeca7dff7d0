#include "regrip/roadmap/store.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>

#include "regrip/core/error.hpp"
#include "regrip/core/rng.hpp"
#include "regrip/roadmap/learned_costs.hpp"

namespace regrip::roadmap {
namespace {

namespace fs = std::filesystem;

class Store : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = fs::temp_directory_path() /
            (std::string("regrip_store_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".db");
    fs::remove(file_);
  }
  void TearDown() override { fs::remove(file_); }
  static Graph randomGraph(int n, std::uint64_t seed) {
    Graph g(Metric(0.05));
    Rng rng(seed);
    for (int i = 0; i < n; ++i)
      g.addVertex(rng.configuration(Eigen::Vector3d::Constant(-0.2), Eigen::Vector3d::Constant(0.2)));
    for (int i = 1; i < n; ++i) g.addEdge(i, rng.uniformInt(0, i - 1));
    return g;
  }
  void sql(const std::string& statement) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file_.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, statement.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  }
  fs::path file_;
};

TEST_F(Store, RoundTripIsExact) {
  const Graph g = randomGraph(200, 4);
  {
    auto s = RoadmapStore::open(file_, "hash-a", true);
    s.saveGraph(g, {{"seed", "4"}});
  }
  auto s = RoadmapStore::open(file_, "hash-a", false);
  const Graph back = s.loadGraph(Metric(0.05));
  ASSERT_EQ(back.vertexCount(), g.vertexCount());
  ASSERT_EQ(back.edgeCount(), g.edgeCount());
  for (int v = 0; v < g.vertexCount(); ++v) {
    EXPECT_EQ(back.vertex(v).p, g.vertex(v).p);  // bit for bit
    EXPECT_EQ(back.vertex(v).q.coeffs(), g.vertex(v).q.coeffs());
  }
  for (int e = 0; e < g.edgeCount(); ++e) {
    EXPECT_EQ(back.edge(e).a, g.edge(e).a);
    EXPECT_EQ(back.edge(e).b, g.edge(e).b);
    EXPECT_EQ(back.edge(e).length, g.edge(e).length);
  }
  EXPECT_EQ(s.metadata("seed"), "4");
  EXPECT_EQ(s.metadata("format_version"), std::to_string(RoadmapStore::kFormatVersion));
}

TEST_F(Store, GrowsIncrementallyAndSavesCosts) {
  Graph g = randomGraph(50, 1);
  auto s = RoadmapStore::open(file_, "h", true);
  s.saveGraph(g);
  EXPECT_EQ(s.loadCosts().vertex, std::vector<double>(50, 0.0));  // nothing learned yet
  EXPECT_EQ(s.loadCosts().edge, std::vector<double>(49, 0.0));
  // Costs round-trip bit for bit, in their own table.
  LearnedCosts c = LearnedCosts::zeros(g);
  Rng rng(9);
  for (double& x : c.vertex) x = rng.uniform01();
  for (double& x : c.edge) x = rng.uniform01();
  c.vertex[7] = 0.0;
  c.events = {3, 5, 0, 10};  // the counts of bumps and unbumps round-trip with them
  s.saveCosts(c);
  {
    const LearnedCosts back = s.loadCosts();
    EXPECT_EQ(back.vertex, c.vertex);
    EXPECT_EQ(back.edge, c.edge);
    EXPECT_EQ(back.events, c.events);
  }
  // The graph grows: the new vertex and edge cost 0, the old costs stay.
  const auto v = g.addVertex(Configuration::identity());
  g.addEdge(v, 0);
  s.saveGraph(g);
  EXPECT_EQ(s.loadGraph(Metric(0.05)).vertexCount(), 51);
  LearnedCosts grown = s.loadCosts();
  ASSERT_TRUE(grown.fits(g));
  EXPECT_EQ(grown.vertex[50], 0.0);
  EXPECT_EQ(grown.edge[49], 0.0);
  EXPECT_EQ(grown.vertex[3], c.vertex[3]);
  c.resizeFor(g);
  EXPECT_EQ(grown.vertex, c.vertex);
  // Saving replaces every cost.
  s.saveCosts(LearnedCosts::zeros(g));
  EXPECT_EQ(s.loadCosts().vertex, std::vector<double>(51, 0.0));
  EXPECT_THROW(s.saveCosts(LearnedCosts::zeros(randomGraph(60, 1))), std::logic_error);  // costs of another roadmap
  EXPECT_THROW(s.saveGraph(randomGraph(10, 2)), std::logic_error);                       // stores only grow
  EXPECT_EQ(s.loadGraph(Metric(0.05)).vertexCount(), 51);  // and the failed save changed nothing
}

// A store of format version 1 (costs as columns of vertices and edges, written
// here by hand in that schema) is migrated in place on open: the costs move to
// the costs table, the columns go, the event counts' table comes (empty: 0), the
// version becomes 3, nothing else changes.
TEST_F(Store, MigratesAVersionOneStoreInPlace) {
  sql(R"sql(
    CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
    CREATE TABLE vertices(id INTEGER PRIMARY KEY, px REAL NOT NULL, py REAL NOT NULL, pz REAL NOT NULL,
      qw REAL NOT NULL, qx REAL NOT NULL, qy REAL NOT NULL, qz REAL NOT NULL,
      cost REAL NOT NULL DEFAULT 0, zones_stale INTEGER NOT NULL DEFAULT 1);
    CREATE TABLE edges(id INTEGER PRIMARY KEY, a INTEGER NOT NULL REFERENCES vertices(id),
      b INTEGER NOT NULL REFERENCES vertices(id), length REAL NOT NULL, cost REAL NOT NULL DEFAULT 0);
    CREATE TABLE zones(vertex INTEGER NOT NULL REFERENCES vertices(id), arm INTEGER NOT NULL,
      grasp INTEGER NOT NULL, length REAL NOT NULL, PRIMARY KEY(vertex, arm, grasp));
    INSERT INTO meta VALUES('format_version', '1'), ('scene_hash', 's'), ('seed', '5');
    INSERT INTO vertices VALUES(0, 0, 0, 0, 1, 0, 0, 0, 0.25, 0), (1, 0.1, 0, 0, 1, 0, 0, 0, 0, 0),
                               (2, 0.1, 0.1, 0, 1, 0, 0, 0, 1.5, 1);
    INSERT INTO edges VALUES(0, 0, 1, 0.1, 0.75), (1, 1, 2, 0.1, 0);
    INSERT INTO zones VALUES(0, 0, 3, 0.02);
  )sql");
  auto s = RoadmapStore::open(file_, "s", false);
  EXPECT_EQ(s.metadata("format_version"), "3");
  EXPECT_EQ(s.metadata("seed"), "5");
  const Graph g = s.loadGraph(Metric(0.05));
  ASSERT_EQ(g.vertexCount(), 3);
  ASSERT_EQ(g.edgeCount(), 2);
  EXPECT_EQ(g.vertex(2).p, Eigen::Vector3d(0.1, 0.1, 0));
  EXPECT_EQ(g.edge(1).a, 1);
  const LearnedCosts c = s.loadCosts();
  EXPECT_EQ(c.vertex, (std::vector<double>{0.25, 0.0, 1.5}));
  EXPECT_EQ(c.edge, (std::vector<double>{0.75, 0.0}));
  EXPECT_EQ(c.events, CostEvents{});
  EXPECT_EQ(s.loadZones().size(), 1u);
  EXPECT_EQ(s.verticesNeedingZones(), (std::vector<VertexId>{2}));
  // The store is now of version 3 for good: it reopens without migrating, and
  // new costs go to the costs table.
  s.saveCosts(LearnedCosts{{0, 0, 0}, {0, 2.0}, {1, 0, 0, 0}});
  auto again = RoadmapStore::open(file_, "s", false);
  EXPECT_EQ(again.loadCosts().edge, (std::vector<double>{0.0, 2.0}));
  EXPECT_EQ(again.loadCosts().events.lazy_bumps, 1);
}

// A store of format version 2 (the costs table, no event counts; written here by
// hand in that schema) is migrated in place on open: the cost_events table comes,
// empty (counts 0: nothing counted the events of a version-2 store), the version
// becomes 3, costs and graph unchanged.
TEST_F(Store, MigratesAVersionTwoStoreInPlace) {
  sql(R"sql(
    CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
    CREATE TABLE vertices(id INTEGER PRIMARY KEY, px REAL NOT NULL, py REAL NOT NULL, pz REAL NOT NULL,
      qw REAL NOT NULL, qx REAL NOT NULL, qy REAL NOT NULL, qz REAL NOT NULL,
      zones_stale INTEGER NOT NULL DEFAULT 1);
    CREATE TABLE edges(id INTEGER PRIMARY KEY, a INTEGER NOT NULL REFERENCES vertices(id),
      b INTEGER NOT NULL REFERENCES vertices(id), length REAL NOT NULL);
    CREATE TABLE zones(vertex INTEGER NOT NULL REFERENCES vertices(id), arm INTEGER NOT NULL,
      grasp INTEGER NOT NULL, length REAL NOT NULL, PRIMARY KEY(vertex, arm, grasp));
    CREATE TABLE costs(kind TEXT NOT NULL CHECK(kind IN ('vertex', 'edge')), id INTEGER NOT NULL,
      cost REAL NOT NULL, PRIMARY KEY(kind, id));
    INSERT INTO meta VALUES('format_version', '2'), ('scene_hash', 's');
    INSERT INTO vertices VALUES(0, 0, 0, 0, 1, 0, 0, 0, 0), (1, 0.1, 0, 0, 1, 0, 0, 0, 0);
    INSERT INTO edges VALUES(0, 0, 1, 0.1);
    INSERT INTO costs VALUES('vertex', 1, 0.5), ('edge', 0, 0.125);
  )sql");
  auto s = RoadmapStore::open(file_, "s", false);
  EXPECT_EQ(s.metadata("format_version"), "3");
  EXPECT_EQ(s.loadGraph(Metric(0.05)).edgeCount(), 1);
  const LearnedCosts c = s.loadCosts();
  EXPECT_EQ(c.vertex, (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(c.edge, (std::vector<double>{0.125}));
  EXPECT_EQ(c.events, CostEvents{});
  LearnedCosts counted = c;
  counted.events.dead_end_bumps = 4;
  s.saveCosts(counted);
  EXPECT_EQ(RoadmapStore::open(file_, "s", false).loadCosts().events.dead_end_bumps, 4);
}

// Forgetting what was learned: costs and counts go, in one transaction; the
// graph, the zones and the metadata stay. Returns what it cleared.
TEST_F(Store, ResetCostsKeepsTheGraphAndZones) {
  Graph g = randomGraph(5, 3);
  auto s = RoadmapStore::open(file_, "h", true);
  s.saveGraph(g, {{"seed", "7"}});
  s.replaceZones({{0, 0, 1, 0.25}}, {}, "gh");
  LearnedCosts c = LearnedCosts::zeros(g);
  c.vertex[2] = 0.5;
  c.edge[1] = 0.25;
  c.edge[3] = 0.75;
  c.events = {2, 3, 1, 10};
  s.saveCosts(c);
  const LearnedCosts cleared = s.resetCosts();
  EXPECT_EQ(cleared.vertex, c.vertex);
  EXPECT_EQ(cleared.edge, c.edge);
  EXPECT_EQ(cleared.events, c.events);
  const LearnedCosts now = s.loadCosts();
  EXPECT_EQ(now.vertex, std::vector<double>(5, 0.0));
  EXPECT_EQ(now.edge, std::vector<double>(4, 0.0));
  EXPECT_EQ(now.events, CostEvents{});
  EXPECT_EQ(s.loadGraph(Metric(0.05)).vertexCount(), 5);
  EXPECT_EQ(s.loadZones().size(), 1u);
  EXPECT_EQ(s.metadata("seed"), "7");
}

TEST_F(Store, ZonesAndStaleVertices) {
  Graph g = randomGraph(5, 3);
  auto s = RoadmapStore::open(file_, "h", true);
  s.saveGraph(g);
  EXPECT_EQ(s.verticesNeedingZones().size(), 5u);
  s.replaceZones({{0, 0, 1, 0.02}, {1, 1, 3, 0.0}}, {}, "grasps-1");
  EXPECT_TRUE(s.verticesNeedingZones().empty());
  EXPECT_EQ(s.loadZones().size(), 2u);
  EXPECT_EQ(s.metadata("grasp_set_hash"), "grasps-1");
  g.addEdge(2, 4);  // a new edge: the zones of 2 and 4 are stale, no others
  s.saveGraph(g);
  EXPECT_EQ(s.verticesNeedingZones(), (std::vector<VertexId>{2, 4}));
  s.replaceZones({{2, 0, 0, 0.01}}, {2, 4}, "grasps-1");
  EXPECT_TRUE(s.verticesNeedingZones().empty());
  EXPECT_EQ(s.loadZones().size(), 3u);
}

TEST_F(Store, RefusesAnotherScene) {
  { RoadmapStore::open(file_, "scene-1", true).saveGraph(randomGraph(3, 1)); }
  try {
    RoadmapStore::open(file_, "scene-2", false);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "scene_hash");
    EXPECT_NE(std::string(e.what()).find(file_.string()), std::string::npos);
  }
  EXPECT_EQ(RoadmapStore::open(file_, "scene-1", false).loadGraph(Metric(1)).vertexCount(), 3);  // nothing lost
}

TEST_F(Store, RefusesAnotherFormatVersion) {
  { RoadmapStore::open(file_, "s", true).saveGraph(randomGraph(3, 1)); }
  sql("UPDATE meta SET value = '99' WHERE key = 'format_version'");
  try {
    RoadmapStore::open(file_, "s", false);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "format_version");
    EXPECT_NE(std::string(e.what()).find("version 99"), std::string::npos);
  }
}

TEST_F(Store, RefusesFilesThatAreNotStores) {
  { std::ofstream(file_) << "hello, not a database\n"; }
  EXPECT_THROW(RoadmapStore::openForReading(file_), InputError);
  fs::remove(file_);
  sql("CREATE TABLE x(a)");
  EXPECT_THROW(RoadmapStore::openForReading(file_), InputError);
  fs::remove(file_);
  EXPECT_THROW(RoadmapStore::open(file_, "s", false), InputError);  // missing, and not created
  EXPECT_FALSE(fs::exists(file_));
}

}  // namespace
}  // namespace regrip::roadmap
