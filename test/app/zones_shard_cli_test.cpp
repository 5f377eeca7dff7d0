// `regrip zones build --shard I/N --out FILE` and `regrip zones merge` as a user
// runs them (docs/robot.md, "Zones across machines"): three shards merged equal a
// one-machine build record for record; a bad --shard, a missing --out, a missing
// shard: status 2 naming the option or the file and field; Ctrl-C: status 130, no
// shard file.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/cli_run.hpp"
#include "regrip/roadmap/store.hpp"

namespace {

namespace fs = std::filesystem;

regrip::test::CliRun run(const std::string& args) {
  return regrip::test::runCommand(std::string(REGRIP_BINARY) + " " + args + " 2>&1");
}

std::string readText(const fs::path& f) {
  std::ifstream in(f);
  return {std::istreambuf_iterator<char>(in), {}};
}

class ZonesShardCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = regrip::test::scratchDir("zones_shard"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(ZonesShardCli, ABadShardIsExitTwoNamingTheOption) {
  const std::string store = "--store " + path("none.db");
  for (const char* bad : {"0/2", "3/2", "1/0", "two", "1-2"}) {
    const auto r = run("zones build " + store + " --shard " + bad + " --out " + path("s"));
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.out;
    EXPECT_NE(r.out.find("field '--shard'"), std::string::npos) << bad << "\n" << r.out;
  }
  const auto no_out = run("zones build " + store + " --shard 1/2");
  EXPECT_EQ(no_out.status, 2);
  EXPECT_NE(no_out.out.find("field '--out'"), std::string::npos) << no_out.out;
  const auto no_shard = run("zones build " + store + " --out " + path("s"));
  EXPECT_EQ(no_shard.status, 2);
  EXPECT_NE(no_shard.out.find("field '--shard'"), std::string::npos) << no_shard.out;
  EXPECT_FALSE(fs::exists(dir_ / "s"));
  const auto no_store = run("zones merge " + store + " " + path("s"));
  EXPECT_EQ(no_store.status, 2) << no_store.out;
}

TEST_F(ZonesShardCli, ThreeShardsMergedEqualTheOneMachineBuild) {
  // A small grasp set (the bundled set's first two grasps), so the build is quick.
  const std::string full = readText(fs::path(REGRIP_TEST_DATA) / ".." / ".." / "data/puzzles/ring_card/grasps.yaml");
  const auto third = full.find("  - id:", full.find("  - id:", full.find("  - id:") + 1) + 1);
  ASSERT_NE(third, std::string::npos);
  std::ofstream(dir_ / "two_grasps.yaml") << full.substr(0, third);
  const std::string grasps = " --grasps " + path("two_grasps.yaml");
  ASSERT_EQ(run("roadmap build --seed 1 --store " + path("one.db")).status, 0);
  fs::copy_file(dir_ / "one.db", dir_ / "many.db");
  const auto one = run("zones build --store " + path("one.db") + grasps);
  ASSERT_EQ(one.status, 0) << one.out;
  for (int i = 1; i <= 3; ++i) {
    const auto r = run("zones build --store " + path("many.db") + grasps + " --shard " + std::to_string(i) +
                       "/3 --out " + path("s" + std::to_string(i)));
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("zones shard " + std::to_string(i) + "/3"), std::string::npos) << r.out;
  }
  // Two of three: refused, naming the first file and the field, the missing one named.
  const auto partial = run("zones merge --store " + path("many.db") + " " + path("s3") + " " + path("s1"));
  EXPECT_EQ(partial.status, 2);
  EXPECT_NE(partial.out.find(path("s3") + ": field 'shard_count'"), std::string::npos) << partial.out;
  EXPECT_NE(partial.out.find("missing 2/3"), std::string::npos) << partial.out;
  EXPECT_TRUE(regrip::roadmap::RoadmapStore::openForReading(dir_ / "many.db").loadZones().empty());
  const auto merged =
      run("zones merge --store " + path("many.db") + " " + path("s3") + " " + path("s1") + " " + path("s2"));
  ASSERT_EQ(merged.status, 0) << merged.out;
  EXPECT_NE(merged.out.find("merged 3 shards"), std::string::npos) << merged.out;
  const auto a = regrip::roadmap::RoadmapStore::openForReading(dir_ / "one.db");
  const auto b = regrip::roadmap::RoadmapStore::openForReading(dir_ / "many.db");
  const auto za = a.loadZones(), zb = b.loadZones();
  const int vertices = a.loadGraph(regrip::Metric(1)).vertexCount();
  ASSERT_EQ(za.size(), std::size_t(vertices) * 2 * 2);  // 2 arms x 2 grasps, each for both arms
  ASSERT_EQ(zb.size(), za.size());
  for (std::size_t i = 0; i < za.size(); ++i) {
    EXPECT_EQ(std::tie(za[i].vertex, za[i].arm, za[i].grasp), std::tie(zb[i].vertex, zb[i].arm, zb[i].grasp));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(za[i].length), std::bit_cast<std::uint64_t>(zb[i].length)) << i;
  }
  EXPECT_EQ(a.metadata("grasp_set_hash"), b.metadata("grasp_set_hash"));
  EXPECT_TRUE(b.verticesNeedingZones().empty());
  // The same zones: a one-machine build of the merged store has nothing to do.
  const auto again = run("zones build --store " + path("many.db") + grasps);
  EXPECT_NE(again.out.find("up to date"), std::string::npos) << again.out;
}

TEST_F(ZonesShardCli, CtrlCStopsAShardBuildAndWritesNoShard) {
  ASSERT_EQ(run("roadmap build --seed 1 --store " + path("s.db")).status, 0);
  const std::string log = path("log"), out = path("shard");
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execl(REGRIP_BINARY, REGRIP_BINARY, "zones", "build", "--store", path("s.db").c_str(), "--threads", "1", "--shard",
          "1/2", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 300 && readText(log).find("computing shard 1/2") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 130) << readText(log);
  EXPECT_NE(readText(log).find("no shard written"), std::string::npos) << readText(log);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
