// The zone shard file (docs/formats.md, "Zone shard"): written whole, read back bit
// for bit (lengths whose decimal forms do not round-trip in few digits), and
// anything that is not a shard of this format refused naming the file and field.
#include "regrip/roadmap/zone_shard_file.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <limits>

#include "regrip/core/error.hpp"

namespace regrip::roadmap {
namespace {

namespace fs = std::filesystem;

class ZoneShardFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("regrip_shard_file_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static void sql(const fs::path& f, const char* statement) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(f.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, statement, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
  }
  std::string refusal(const fs::path& f) {
    try {
      (void)readZoneShardFile(f);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(accepted)";
  }
  fs::path dir_;
};

TEST_F(ZoneShardFileTest, RoundTripsBitForBit) {
  ZoneShardFile s;
  s.meta = {{"shard_index", "2"}, {"shard_count", "3"}, {"inputs_hash", "0123456789abcdef"}};
  s.vertices = {4, 0, 7};  // in the build's order, which is kept
  s.pairs = {{0, 1}, {1, 0}, {1, 5}};
  s.zones = {{0, 0, 1, 0.1 + 0.2},
             {0, 1, 5, std::nextafter(0.04, 1.0)},
             {4, 1, 0, std::numeric_limits<double>::denorm_min()},
             {7, 0, 1, 0.0}};
  const fs::path f = dir_ / "s.shard";
  writeZoneShardFile(f, s);
  EXPECT_FALSE(fs::exists(dir_ / "s.shard.tmp"));
  const ZoneShardFile r = readZoneShardFile(f);
  EXPECT_EQ(r.meta, s.meta);  // `format` is the reader's
  EXPECT_EQ(r.vertices, s.vertices);
  EXPECT_EQ(r.pairs, s.pairs);
  ASSERT_EQ(r.zones.size(), s.zones.size());
  for (std::size_t i = 0; i < s.zones.size(); ++i) {
    EXPECT_EQ(r.zones[i].vertex, s.zones[i].vertex);
    EXPECT_EQ(r.zones[i].arm, s.zones[i].arm);
    EXPECT_EQ(r.zones[i].grasp, s.zones[i].grasp);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(r.zones[i].length), std::bit_cast<std::uint64_t>(s.zones[i].length));
  }
  // Written again: replaced whole.
  s.zones.pop_back();
  writeZoneShardFile(f, s);
  EXPECT_EQ(readZoneShardFile(f).zones.size(), 3u);
}

TEST_F(ZoneShardFileTest, WhatIsNotAShardIsRefusedNamingFileAndField) {
  EXPECT_NE(refusal(dir_ / "missing").find("not found"), std::string::npos);
  std::ofstream(dir_ / "text") << "zones, but not SQLite\n";
  EXPECT_NE(refusal(dir_ / "text").find("not a zone shard"), std::string::npos) << refusal(dir_ / "text");
  // A roadmap store (a meta table, but no format): the easy mix-up.
  const auto store = dir_ / "store.db";
  { (void)RoadmapStore::open(store, "h", true); }
  EXPECT_NE(refusal(store).find(store.string() + ": field 'format'"), std::string::npos) << refusal(store);
  // Another format version.
  const fs::path f = dir_ / "s.shard";
  writeZoneShardFile(f, ZoneShardFile{});
  sql(f, "UPDATE meta SET value = 'regrip-zone-shard/9' WHERE key = 'format'");
  EXPECT_NE(refusal(f).find("field 'format'"), std::string::npos) << refusal(f);
  // A malformed record.
  writeZoneShardFile(f, ZoneShardFile{{}, {0}, {{0, 0}}, {{0, 0, 0, 0.5}}});
  sql(f, "UPDATE zones SET length = -1");
  EXPECT_NE(refusal(f).find(f.string() + ": field 'zones'"), std::string::npos) << refusal(f);
}

}  // namespace
}  // namespace regrip::roadmap
