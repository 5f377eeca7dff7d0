// Zones across machines (docs/robot.md, "Zones across machines"): the slices of a
// build are disjoint, cover it and are balanced (counted by hand); N shards merged
// equal the one-machine build record for record, bit for bit, with the same inputs
// hash, for N = 1, 2, 3 and for an incremental build; every kind of shard that does
// not belong is refused naming the file and the field, and leaves the store as it was.
#include "regrip/grasps/zone_shards.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <fstream>

#include "fixture.hpp"
#include "regrip/core/error.hpp"
#include "regrip/roadmap/zone_shard_file.hpp"

namespace regrip::grasps {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

TEST(ZoneShardParse, TakesIOfNFromOne) {
  EXPECT_EQ(ZoneShard::parse("2/3", "--shard").index, 2);
  EXPECT_EQ(ZoneShard::parse("2/3", "--shard").count, 3);
  EXPECT_EQ(ZoneShard::parse("1/1", "--shard").str(), "1/1");
  EXPECT_TRUE(ZoneShard::parse("1/1", "--shard").whole());
  for (const char* bad : {"0/3", "4/3", "1/0", "0/0", "3", "", "/", "a/b", "-1/3", "+1/3", " 1/3", "1/3x", "1//3"}) {
    try {
      (void)ZoneShard::parse(bad, "--shard");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos) << e.what();
    }
  }
}

// Counts by hand: task (v, p) is in slice ((v + p) mod N) + 1.
TEST(ZoneShardSlices, AreDisjointCoverTheBuildAndAreBalanced) {
  // 5 vertices x 6 pairs, 3 slices: 30 tasks, 10 each; every vertex's 6 pairs 2 per
  // slice; every pair's 5 vertices 2, 2 and 1 over the slices.
  const int V = 5, P = 6, N = 3;
  std::vector<int> per_slice(N, 0);
  for (int v = 0; v < V; ++v) {
    std::vector<int> of_vertex(N, 0);
    for (int p = 0; p < P; ++p) {
      int owners = 0;
      for (int i = 1; i <= N; ++i)
        if (ZoneShard{i, N}.contains(v, std::size_t(p))) {
          ++owners;
          ++per_slice[i - 1];
          ++of_vertex[i - 1];
        }
      EXPECT_EQ(owners, 1) << v << " " << p;
    }
    EXPECT_EQ(of_vertex, (std::vector<int>{2, 2, 2})) << v;
  }
  EXPECT_EQ(per_slice, (std::vector<int>{10, 10, 10}));
  for (int p = 0; p < P; ++p) {
    std::vector<int> of_pair(N, 0);
    for (int v = 0; v < V; ++v)
      for (int i = 1; i <= N; ++i) of_pair[i - 1] += ZoneShard{i, N}.contains(v, std::size_t(p));
    std::sort(of_pair.begin(), of_pair.end());
    EXPECT_EQ(of_pair, (std::vector<int>{1, 2, 2})) << p;
  }
  // More machines than pairs (2 pairs, 4 slices, 8 vertices): 16 tasks, 4 each --
  // where slicing by vertex alone would also do, and by pair alone would leave two idle.
  std::vector<int> wide(4, 0);
  for (int v = 0; v < 8; ++v)
    for (int p = 0; p < 2; ++p)
      for (int i = 1; i <= 4; ++i) wide[i - 1] += ZoneShard{i, 4}.contains(v, std::size_t(p));
  EXPECT_EQ(wide, (std::vector<int>{4, 4, 4, 4}));
  EXPECT_TRUE(ZoneShard{}.whole());
  for (int v = 0; v < 5; ++v) EXPECT_TRUE(ZoneShard{}.contains(v, 3));
}

class ZoneShards : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("regrip_zone_shards_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const auto& b = test::Bundled::get();
    robot_ = b.robot;
    robot_.grasps = test::subset(b.robot.grasps, {"aligned_194", "aligned_166", "side_110"});
    checker_ = std::make_unique<GraspChecker>(robot_.model, robot_.X_WR, b.puzzle.scene.world(), robot_.grasps);
    inputs_ = zoneInputs(robot_, checker_->params());
    // Around aligned_194 facing the card (as in zones_test): feasible and
    // infeasible grasps, an edge into the card.
    const test::FrontOfCard f(robot_.grasps.grasps[0]);
    X0_ = f.X0;
    graph_ = f.graph;
  }
  void TearDown() override { fs::remove_all(dir_); }

  Configuration moved(const Vector3d& d) const { return Configuration(X0_.p + d, X0_.q); }
  std::string sceneHash() const { return test::Bundled::get().puzzle.scene.geometryHash(); }
  roadmap::RoadmapStore newStore(const std::string& name, const roadmap::Graph& g) const {
    auto s = roadmap::RoadmapStore::open(dir_ / name, sceneHash(), true);
    s.saveGraph(g);
    return s;
  }
  /// Shards 1..n of the build of `store` (files shard_<tag>_<i>_of_<n>), last first;
  /// of every vertex (`--all`) when `all_`.
  std::vector<fs::path> shards(const roadmap::RoadmapStore& store, const roadmap::Graph& g, int n,
                               const std::string& tag, const GraspChecker* checker = nullptr,
                               const ZoneInputs* inputs = nullptr, ZoneParams params = {}) const {
    std::vector<fs::path> files;
    for (int i = n; i >= 1; --i) {
      params.shard = {i, n};
      files.push_back(dir_ / ("shard_" + tag + "_" + std::to_string(i) + "_of_" + std::to_string(n)));
      const ZoneShardResult r = buildZoneShard(store, checker ? *checker : *checker_, g, inputs ? *inputs : inputs_,
                                               all_, params, files.back());
      EXPECT_EQ(r.status, ZoneShardResult::Status::kWritten);
    }
    return files;
  }
  static void expectSameZones(const roadmap::RoadmapStore& a, const roadmap::RoadmapStore& b) {
    const auto za = a.loadZones(), zb = b.loadZones();
    ASSERT_EQ(za.size(), zb.size());
    for (std::size_t i = 0; i < za.size(); ++i) {
      EXPECT_EQ(za[i].vertex, zb[i].vertex);
      EXPECT_EQ(za[i].arm, zb[i].arm);
      EXPECT_EQ(za[i].grasp, zb[i].grasp);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(za[i].length), std::bit_cast<std::uint64_t>(zb[i].length)) << i;
    }
    EXPECT_EQ(a.metadata(kZoneInputsKey), b.metadata(kZoneInputsKey));
    EXPECT_EQ(a.verticesNeedingZones(), b.verticesNeedingZones());
  }
  /// The merge is refused naming `file` and `field`, and the store keeps its zones.
  void expectRefused(roadmap::RoadmapStore& store, const std::vector<fs::path>& files, const fs::path& file,
                     const std::string& field) {
    const auto before = store.loadZones();
    const std::string hash = store.metadata(kZoneInputsKey);
    try {
      (void)mergeZoneShards(store, files);
      ADD_FAILURE() << "merged; expected a refusal naming " << file << " and " << field;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string() + ": field '" + field + "'"), std::string::npos) << e.what();
    }
    const auto after = store.loadZones();
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t i = 0; i < after.size(); ++i)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(after[i].length), std::bit_cast<std::uint64_t>(before[i].length));
    EXPECT_EQ(store.metadata(kZoneInputsKey), hash);
  }

  fs::path dir_;
  PuzzleRobot robot_;
  std::unique_ptr<GraspChecker> checker_;
  ZoneInputs inputs_;
  Configuration X0_;
  roadmap::Graph graph_{Metric(0.05)};
  bool all_ = false;
};

TEST_F(ZoneShards, MergedShardsEqualTheOneMachineBuildBitForBit) {
  // 5 vertices x 2 arms x 3 grasps (each grasp for both arms).
  ASSERT_EQ(zonePairs(*checker_).size(), 6u);
  auto one = newStore("one.db", graph_);
  ASSERT_EQ(buildZones(one, *checker_, graph_, inputs_.hash, false).status, ZoneBuildResult::Status::kBuilt);
  ASSERT_EQ(one.loadZones().size(), 30u);
  for (int n : {1, 2, 3}) {
    SCOPED_TRACE("N = " + std::to_string(n));
    auto many = newStore("many_" + std::to_string(n) + ".db", graph_);
    const auto files = shards(many, graph_, n, "full");
    for (const auto& f : files) EXPECT_EQ(roadmap::readZoneShardFile(f).zones.size(), 30u / n);  // 30, 15, 10
    EXPECT_TRUE(many.loadZones().empty());  // building shards only reads the store
    const ZoneMergeResult m = mergeZoneShards(many, files);
    EXPECT_EQ(m.status, ZoneMergeResult::Status::kMerged);
    EXPECT_EQ(m.shards, n);
    EXPECT_EQ(m.records, 30u);
    EXPECT_EQ(m.inputs_hash, inputs_.hash);
    expectSameZones(one, many);
    // Up to date now: shards built again hold nothing, and merging them changes nothing.
    const auto again = shards(many, graph_, n, "again");
    EXPECT_EQ(mergeZoneShards(many, again).status, ZoneMergeResult::Status::kNothingToMerge);
    expectSameZones(one, many);
  }
}

TEST_F(ZoneShards, AnIncrementalBuildMergesAsTheOneMachineBuildDoes) {
  auto one = newStore("one.db", graph_);
  auto many = newStore("many.db", graph_);
  (void)buildZones(one, *checker_, graph_, inputs_.hash, false);
  ASSERT_EQ(mergeZoneShards(many, shards(many, graph_, 2, "first")).status, ZoneMergeResult::Status::kMerged);
  const auto old_files = shards(many, graph_, 2, "old");  // up to date: nothing to merge
  // The roadmap grows: a vertex joined to vertex 2; vertices 2 and 5 are stale.
  roadmap::Graph grown = graph_;
  grown.addVertex(moved({0.05, 0, 0.03}));
  grown.addEdge(2, 5);
  one.saveGraph(grown);
  many.saveGraph(grown);
  ASSERT_EQ(many.verticesNeedingZones(), (std::vector<roadmap::VertexId>{2, 5}));
  // Shards of the old roadmap no longer fit.
  expectRefused(many, old_files, old_files.front(), "graph_hash");
  const auto r = buildZones(one, *checker_, grown, inputs_.hash, false);
  EXPECT_EQ(r.plan.reason, ZoneBuildPlan::Reason::kEdgesChanged);
  const auto files = shards(many, grown, 3, "grown");
  {
    // Planned on top of the store's zones for these inputs: once the store holds
    // zones of other inputs (seed 2), the shards of the stale vertices no longer fit.
    auto copy = newStore("copy.db", graph_);
    (void)buildZones(copy, *checker_, graph_, inputs_.hash, false);
    copy.saveGraph(grown);
    const auto copy_files = shards(copy, grown, 2, "copy");
    ZoneParams seeded;
    seeded.seed = 2;
    (void)buildZones(copy, *checker_, grown, zoneInputsHash(robot_, checker_->params(), seeded), false, seeded);
    expectRefused(copy, copy_files, copy_files.front(), "plan");
  }
  const roadmap::ZoneShardFile f = roadmap::readZoneShardFile(files.front());
  EXPECT_EQ(f.vertices, (std::vector<roadmap::VertexId>{2, 5}));
  EXPECT_EQ(f.meta.at("plan"), "edges_changed");
  const ZoneMergeResult m = mergeZoneShards(many, files);
  EXPECT_EQ(m.reason, ZoneBuildPlan::Reason::kEdgesChanged);
  EXPECT_EQ(m.records, 2u * 6);
  expectSameZones(one, many);
  EXPECT_EQ(many.loadZones().size(), 36u);
}

TEST_F(ZoneShards, ShardsThatDoNotBelongAreRefusedAndTheStoreKeepsItsZones) {
  auto store = newStore("store.db", graph_);
  (void)buildZones(store, *checker_, graph_, inputs_.hash, false);  // zones to lose, if a refusal lost anything
  all_ = true;                                                      // shards of every vertex: the same zones again
  const auto good = shards(store, graph_, 3, "good");               // 3/3, 2/3, 1/3
  ASSERT_EQ(roadmap::readZoneShardFile(good[2]).zones.size(), 10u);
  const auto& b = test::Bundled::get();

  // Another robot: the bundled puzzle's second placement (another robot.yaml).
  PuzzleRobot far = loadPuzzleRobot(b.puzzle, b.puzzle.dir / "robot_far.yaml");
  far.grasps = robot_.grasps;
  const GraspChecker far_checker(far.model, far.X_WR, b.puzzle.scene.world(), far.grasps);
  const ZoneInputs far_inputs = zoneInputs(far, far_checker.params());
  ASSERT_NE(far_inputs.robot, inputs_.robot);
  ASSERT_EQ(far_inputs.grasp_set, inputs_.grasp_set);
  const auto far_files = shards(store, graph_, 3, "far", &far_checker, &far_inputs);
  expectRefused(store, {good[2], good[1], far_files[0]}, far_files[0], "robot_hash");

  // Another grasp set (the pairs differ too: the grasp set is named first).
  PuzzleRobot other = robot_;
  other.grasps = test::subset(b.robot.grasps, {"aligned_194", "aligned_166"});
  const GraspChecker other_checker(other.model, other.X_WR, b.puzzle.scene.world(), other.grasps);
  const ZoneInputs other_inputs = zoneInputs(other, other_checker.params());
  const auto other_files = shards(store, graph_, 3, "grasps", &other_checker, &other_inputs);
  expectRefused(store, {good[0], other_files[1], good[2]}, other_files[1], "grasp_set_hash");

  // Other zone parameters (the seed).
  ZoneParams seeded;
  seeded.seed = 2;
  const ZoneInputs seed_inputs = zoneInputs(robot_, checker_->params(), seeded);
  const auto seed_files = shards(store, graph_, 3, "seed", nullptr, &seed_inputs, seeded);
  expectRefused(store, {good[0], good[1], seed_files[2]}, seed_files[2], "params_hash");

  // Another number of shards.
  const auto halves = shards(store, graph_, 2, "halves");
  expectRefused(store, {good[0], good[1], halves[0]}, halves[0], "shard_count");

  // Another roadmap: the shards of a store with one vertex more.
  roadmap::Graph bigger = graph_;
  bigger.addVertex(moved({0, 0.05, 0.05}));
  bigger.addEdge(3, 5);
  auto other_store = newStore("other.db", bigger);
  const auto bigger_files = shards(other_store, bigger, 3, "bigger");
  expectRefused(store, {good[0], bigger_files[1], good[2]}, bigger_files[1], "graph_hash");  // against each other
  expectRefused(store, bigger_files, bigger_files[0], "graph_hash");                         // against the store

  // The same shard twice, and missing shards (named).
  expectRefused(store, {good[0], good[1], good[1]}, good[1], "shard_index");
  expectRefused(store, {good[2], good[0]}, good[2], "shard_count");
  try {
    (void)mergeZoneShards(store, {good[2], good[0]});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing 2/3"), std::string::npos) << e.what();
  }

  // A shard holding a record of another slice (overlapping shards), and one missing a record.
  roadmap::ZoneShardFile s1 = roadmap::readZoneShardFile(good[2]);  // 1/3
  const roadmap::ZoneShardFile s2 = roadmap::readZoneShardFile(good[1]);
  roadmap::ZoneShardFile overlap = s1;
  overlap.zones.push_back(s2.zones.front());
  std::sort(overlap.zones.begin(), overlap.zones.end(), [](const auto& a, const auto& c) {
    return std::tie(a.vertex, a.arm, a.grasp) < std::tie(c.vertex, c.arm, c.grasp);
  });
  const fs::path overlapping = dir_ / "overlap_1_of_3";
  roadmap::writeZoneShardFile(overlapping, overlap);
  expectRefused(store, {good[0], good[1], overlapping}, overlapping, "zones");
  // A record moved from shard 2/3 to 1/3 (each the right size, no record twice).
  roadmap::ZoneShardFile moved1 = s1, moved2 = s2;
  moved1.zones.back() = s2.zones.front();
  moved2.zones.erase(moved2.zones.begin());
  moved2.zones.push_back(s1.zones.back());
  const fs::path moved1_file = dir_ / "moved_1_of_3", moved2_file = dir_ / "moved_2_of_3";
  roadmap::writeZoneShardFile(moved1_file, moved1);
  roadmap::writeZoneShardFile(moved2_file, moved2);
  expectRefused(store, {good[0], moved1_file, moved2_file}, moved1_file, "zones");
  roadmap::ZoneShardFile truncated = s1;
  truncated.zones.pop_back();
  const fs::path short_file = dir_ / "short_1_of_3";
  roadmap::writeZoneShardFile(short_file, truncated);
  expectRefused(store, {good[0], good[1], short_file}, short_file, "zones");

  // Not a shard: the store itself.
  expectRefused(store, {good[0], good[1], store.file()}, store.file(), "format");

  // And the good ones still merge (the same zones again: --all).
  const auto before = store.loadZones();
  const ZoneMergeResult m = mergeZoneShards(store, good);
  EXPECT_EQ(m.status, ZoneMergeResult::Status::kMerged);
  EXPECT_EQ(m.reason, ZoneBuildPlan::Reason::kAll);
  ASSERT_EQ(store.loadZones().size(), before.size());
}

TEST_F(ZoneShards, ACancelledShardBuildWritesNothing) {
  auto store = newStore("store.db", graph_);
  const std::atomic<bool> cancel{true};
  ZoneParams params;
  params.shard = {1, 2};
  const fs::path out = dir_ / "shard";
  const ZoneShardResult r = buildZoneShard(store, *checker_, graph_, inputs_, false, params, out, {}, &cancel);
  EXPECT_EQ(r.status, ZoneShardResult::Status::kCancelled);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
}

}  // namespace
}  // namespace regrip::grasps
