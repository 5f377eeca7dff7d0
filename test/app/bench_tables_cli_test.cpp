// `regrip bench table1` and `bench table2` as a user runs them on a fresh cache:
// the JSON and markdown files (and the plots: scripts/install-deps installs
// matplotlib) written under --out, Table II's schedule (the obstacle in runs 3-6
// of 9), the paper's numbers beside ours, and the user's store left without
// learned costs. No timing is asserted.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli_run.hpp"
#include "regrip/roadmap/store.hpp"

namespace {

namespace fs = std::filesystem;

/// Runs regrip with XDG_CACHE_HOME=cache; stdout returned, stderr into dir/stderr.txt.
std::pair<int, std::string> regrip(const fs::path& dir, const std::string& args) {
  const auto r = regrip::test::runCommand("XDG_CACHE_HOME=" + (dir / "cache").string() + " " + REGRIP_BINARY + " " +
                                          args + " 2>" + (dir / "stderr.txt").string());
  return {r.status, r.out};
}

std::string fileText(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool isPng(const fs::path& f) { return fileText(f).rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

class BenchTablesCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = regrip::test::scratchDir("tables"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(BenchTablesCli, BothTablesWriteTheirFilesAndLeaveTheStoreWithoutCosts) {
  // Table II first: it builds the default store once; Table I reuses it.
  const auto [st2, out2] = regrip(dir_, "bench table2 --json --out " + (dir_ / "out").string());
  ASSERT_EQ(st2, 0) << out2 << fileText(dir_ / "stderr.txt");
  const auto t2 = nlohmann::json::parse(out2);
  EXPECT_EQ(t2, nlohmann::json::parse(fileText(dir_ / "out" / "table2.json")));
  // The paper's schedule (IV-B): runs 1-2 plain, the obstacle in 3-6, removed for 7-9.
  ASSERT_EQ(t2["runs"].size(), 9u);
  for (int r = 1; r <= 9; ++r) {
    const bool obstacle = r >= 3 && r <= 6;
    EXPECT_EQ(t2["schedule"][r - 1]["obstacle"], obstacle) << "run " << r;
    EXPECT_EQ(t2["runs"][r - 1]["obstacle"], obstacle) << "run " << r;
    EXPECT_EQ(t2["runs"][r - 1]["seed"], 1);
  }
  EXPECT_TRUE(t2["same_ends"].get<bool>());  // change and change_obstacle: hole A to hole B
  // The block stands on change's straight slide (problems.yaml): the first run with
  // it finds invalid configurations there and bumps costs, which the table keeps.
  const auto& c3 = t2["runs"][2]["costs_after"];
  EXPECT_GT(c3["vertices_nonzero"].get<int>() + c3["edges_nonzero"].get<int>(), 0);
  EXPECT_EQ(t2["paper"][2]["grasp_selection_s"], 79.51);  // the paper's Table II, run 3
  EXPECT_EQ(t2["claims"].size(), 4u);
  EXPECT_NE(fileText(dir_ / "out" / "table2.md").find("| 3 | yes |"), std::string::npos);
  EXPECT_TRUE(isPng(dir_ / "out" / "table2.png")) << fileText(dir_ / "stderr.txt");
  EXPECT_TRUE(fs::exists(dir_ / "out" / "table2.svg"));

  const fs::path store = t2["store"].get<std::string>();
  const auto costs = regrip::roadmap::RoadmapStore::openForReading(store).loadCosts();
  for (double c : costs.vertex) EXPECT_EQ(c, 0.0);  // learned in memory only
  for (double c : costs.edge) EXPECT_EQ(c, 0.0);

  const auto [st1, out1] = regrip(dir_, "bench table1 --runs 1 --json --out " + (dir_ / "out").string());
  ASSERT_EQ(st1, 0) << out1 << fileText(dir_ / "stderr.txt");
  EXPECT_EQ(fileText(dir_ / "stderr.txt").find("growing the roadmap"), std::string::npos);  // reused
  const auto t1 = nlohmann::json::parse(out1);
  ASSERT_EQ(t1["cells"].size(), 6u);  // change, flip, dhook x m = all, 8
  EXPECT_EQ(t1["cells"][0]["problem"], "change");
  EXPECT_EQ(t1["cells"][0]["m"], "all");
  EXPECT_EQ(t1["cells"][0]["paper"]["grasp_selection_s"]["mean"], 6.5);  // the paper's Table I
  EXPECT_EQ(t1["cells"][1]["paper"]["grasp_switches"], 2);
  EXPECT_EQ(t1["records"].size(), 6u);
  EXPECT_EQ(t1["claims"].size(), 3u);
  EXPECT_GE(t1["machine"]["cores"].get<int>(), 1);
  EXPECT_FALSE(t1["machine"]["cpu"].get<std::string>().empty());
  EXPECT_TRUE(isPng(dir_ / "out" / "table1.png")) << fileText(dir_ / "stderr.txt");
  EXPECT_NE(fileText(dir_ / "out" / "table1.md").find("| change | ∞ |"), std::string::npos);
}

TEST_F(BenchTablesCli, BadInputIsStatusTwo) {
  EXPECT_EQ(regrip(dir_, "bench table1 --runs 0").first, 2);
  EXPECT_EQ(regrip(dir_, "bench table2 --seed 0").first, 2);
  EXPECT_EQ(regrip(dir_, "bench table2 --store " + (dir_ / "missing.db").string()).first, 2);
}

}  // namespace
