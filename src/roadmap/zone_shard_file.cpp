#include "regrip/roadmap/zone_shard_file.hpp"

#include <cmath>

#include "detail/sqlite.hpp"
#include "regrip/core/error.hpp"

namespace regrip::roadmap {

namespace {

using detail::exec;
using detail::Stmt;
using detail::Transaction;

constexpr const char* kKind = "zone shard";

// docs/formats.md, "Zone shard". The primary keys refuse a record twice.
constexpr const char* kSchema = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE vertices(pos INTEGER PRIMARY KEY, vertex INTEGER NOT NULL);
CREATE TABLE pairs(pos INTEGER PRIMARY KEY, arm INTEGER NOT NULL, grasp INTEGER NOT NULL);
CREATE TABLE zones(
  vertex INTEGER NOT NULL, arm INTEGER NOT NULL, grasp INTEGER NOT NULL, length REAL NOT NULL,
  PRIMARY KEY(vertex, arm, grasp));
)sql";

/// Closes the database when it goes out of scope.
struct Db {
  sqlite3* db = nullptr;
  ~Db() { sqlite3_close(db); }
};

}  // namespace

void writeZoneShardFile(const std::filesystem::path& file, const ZoneShardFile& shard) {
  REGRIP_CHECK(!shard.meta.count("format"), "the writer writes the format");
  const auto tmp = std::filesystem::path(file.string() + ".tmp");
  const std::string f = tmp.string();
  std::filesystem::remove(tmp);
  {
    Db d{detail::openDb(tmp, true, kKind)};
    Transaction t(d.db, f, kKind);
    exec(d.db, kSchema, f, kKind);
    Stmt m(d.db, "INSERT INTO meta(key, value) VALUES(?, ?)", f, kKind);
    m.bind(1, std::string("format")).bind(2, std::string(ZoneShardFile::kFormat)).run();
    for (const auto& [k, v] : shard.meta) m.bind(1, k).bind(2, v).run();
    Stmt v(d.db, "INSERT INTO vertices(pos, vertex) VALUES(?, ?)", f, kKind);
    for (std::size_t i = 0; i < shard.vertices.size(); ++i) v.bind(1, (long long)i).bind(2, shard.vertices[i]).run();
    Stmt p(d.db, "INSERT INTO pairs(pos, arm, grasp) VALUES(?, ?, ?)", f, kKind);
    for (std::size_t i = 0; i < shard.pairs.size(); ++i)
      p.bind(1, (long long)i).bind(2, shard.pairs[i].arm).bind(3, shard.pairs[i].grasp).run();
    Stmt z(d.db, "INSERT INTO zones(vertex, arm, grasp, length) VALUES(?, ?, ?, ?)", f, kKind);
    for (const auto& r : shard.zones) z.bind(1, r.vertex).bind(2, r.arm).bind(3, r.grasp).bind(4, r.length).run();
    t.commit();
  }
  std::filesystem::rename(tmp, file);  // a shard file exists whole or not at all
}

ZoneShardFile readZoneShardFile(const std::filesystem::path& file) {
  const std::string f = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InputError(f, "", "zone shard file not found");
  Db d{detail::openDb(file, false, kKind)};
  bool has_meta = false;
  try {
    Stmt q(d.db, "SELECT count(*) FROM sqlite_master WHERE type='table' AND name='meta'", f, kKind);
    has_meta = q.step() && q.integer(0) == 1;
  } catch (const InputError&) {
    throw InputError(f, "", "not a zone shard (not an SQLite database)");
  }
  if (!has_meta) throw InputError(f, "", "not a zone shard (no meta table)");
  ZoneShardFile out;
  {
    Stmt q(d.db, "SELECT key, value FROM meta ORDER BY key", f, kKind);
    while (q.step()) out.meta[q.text(0)] = q.text(1);
  }
  const auto format = out.meta.find("format");
  if (format == out.meta.end() || format->second != ZoneShardFile::kFormat)
    throw InputError(f, "format",
                     "not a zone shard of this regrip: format '" +
                         (format == out.meta.end() ? std::string("(none)") : format->second) + "', expected '" +
                         ZoneShardFile::kFormat + "'");
  out.meta.erase(format);
  Stmt v(d.db, "SELECT pos, vertex FROM vertices ORDER BY pos", f, kKind);
  while (v.step()) {
    if (v.integer(0) != (long long)out.vertices.size() || v.integer(1) < 0)
      throw InputError(f, "vertices", "row " + std::to_string(v.integer(0)) + " is malformed (corrupt shard)");
    out.vertices.push_back(VertexId(v.integer(1)));
  }
  Stmt p(d.db, "SELECT pos, arm, grasp FROM pairs ORDER BY pos", f, kKind);
  while (p.step()) {
    if (p.integer(0) != (long long)out.pairs.size() || p.integer(1) < 0 || p.integer(2) < 0)
      throw InputError(f, "pairs", "row " + std::to_string(p.integer(0)) + " is malformed (corrupt shard)");
    out.pairs.push_back({int(p.integer(1)), int(p.integer(2))});
  }
  Stmt z(d.db, "SELECT vertex, arm, grasp, length FROM zones ORDER BY vertex, arm, grasp", f, kKind);
  while (z.step()) {
    const ZoneRecord r{VertexId(z.integer(0)), int(z.integer(1)), int(z.integer(2)), z.real(3)};
    if (r.vertex < 0 || r.arm < 0 || r.grasp < 0 || !std::isfinite(r.length) || r.length < 0)
      throw InputError(f, "zones",
                       "record (" + std::to_string(r.vertex) + ", " + std::to_string(r.arm) + ", " +
                           std::to_string(r.grasp) + ") is malformed (corrupt shard)");
    out.zones.push_back(r);
  }
  return out;
}

}  // namespace regrip::roadmap
