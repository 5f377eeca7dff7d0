#include "regrip/roadmap/store.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "detail/sqlite.hpp"
#include "regrip/core/error.hpp"

namespace regrip::roadmap {

namespace {

// Schema, version 3 (docs/formats.md). Ids are the graph's dense indices. The
// learned costs have their own table (version 1 kept them as columns of vertices
// and edges): the roadmap's geometry and what planning learned on it are apart.
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS vertices(
  id INTEGER PRIMARY KEY, px REAL NOT NULL, py REAL NOT NULL, pz REAL NOT NULL,
  qw REAL NOT NULL, qx REAL NOT NULL, qy REAL NOT NULL, qz REAL NOT NULL,
  zones_stale INTEGER NOT NULL DEFAULT 1);
CREATE TABLE IF NOT EXISTS edges(
  id INTEGER PRIMARY KEY, a INTEGER NOT NULL REFERENCES vertices(id),
  b INTEGER NOT NULL REFERENCES vertices(id), length REAL NOT NULL);
CREATE TABLE IF NOT EXISTS zones(
  vertex INTEGER NOT NULL REFERENCES vertices(id), arm INTEGER NOT NULL, grasp INTEGER NOT NULL,
  length REAL NOT NULL, PRIMARY KEY(vertex, arm, grasp));
CREATE TABLE IF NOT EXISTS costs(
  kind TEXT NOT NULL CHECK(kind IN ('vertex', 'edge')), id INTEGER NOT NULL, cost REAL NOT NULL,
  PRIMARY KEY(kind, id));
CREATE TABLE IF NOT EXISTS cost_events(
  source TEXT PRIMARY KEY CHECK(source IN ('lazy_bumps', 'lazy_unbumps', 'dead_end_bumps', 'plan_unbumps')),
  count INTEGER NOT NULL CHECK(count >= 0));
)sql";

// Version 2 -> 3, in place: the counts of bumps and unbumps by source get their
// table (a missing row means 0: a version-2 store's costs came from uncounted
// events). Run in one transaction with the version bump, like kMigrate1To2.
constexpr const char* kMigrate2To3 = R"sql(
CREATE TABLE cost_events(
  source TEXT PRIMARY KEY CHECK(source IN ('lazy_bumps', 'lazy_unbumps', 'dead_end_bumps', 'plan_unbumps')),
  count INTEGER NOT NULL CHECK(count >= 0));
UPDATE meta SET value = '3' WHERE key = 'format_version';
)sql";

/// The cost_events rows and the counters they hold.
struct EventColumn {
  const char* source;
  long long CostEvents::*count;
};
constexpr EventColumn kEventColumns[] = {{"lazy_bumps", &CostEvents::lazy_bumps},
                                         {"lazy_unbumps", &CostEvents::lazy_unbumps},
                                         {"dead_end_bumps", &CostEvents::dead_end_bumps},
                                         {"plan_unbumps", &CostEvents::plan_unbumps}};

// Version 1 -> 2, in place: the cost columns move into the costs table (only the
// non-zero ones: a missing row means 0), the columns go. SQLite's DDL is
// transactional, so the caller runs this in one transaction with the version bump.
constexpr const char* kMigrate1To2 = R"sql(
CREATE TABLE costs(
  kind TEXT NOT NULL CHECK(kind IN ('vertex', 'edge')), id INTEGER NOT NULL, cost REAL NOT NULL,
  PRIMARY KEY(kind, id));
INSERT INTO costs(kind, id, cost) SELECT 'vertex', id, cost FROM vertices WHERE cost != 0;
INSERT INTO costs(kind, id, cost) SELECT 'edge', id, cost FROM edges WHERE cost != 0;
ALTER TABLE vertices DROP COLUMN cost;
ALTER TABLE edges DROP COLUMN cost;
UPDATE meta SET value = '2' WHERE key = 'format_version';
)sql";

using detail::exec;
using detail::nowIso;
using detail::openDb;
using detail::Stmt;
using detail::Transaction;

}  // namespace

RoadmapStore::RoadmapStore(std::filesystem::path file, sqlite3* db) : file_(std::move(file)), db_(db) {}
RoadmapStore::RoadmapStore(RoadmapStore&& o) noexcept : file_(std::move(o.file_)), db_(o.db_) { o.db_ = nullptr; }
RoadmapStore& RoadmapStore::operator=(RoadmapStore&& o) noexcept {
  if (this != &o) {
    sqlite3_close(db_);
    file_ = std::move(o.file_);
    db_ = o.db_;
    o.db_ = nullptr;
  }
  return *this;
}
RoadmapStore::~RoadmapStore() { sqlite3_close(db_); }

RoadmapStore RoadmapStore::openForReading(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw InputError(file.string(), "", "roadmap store not found");
  RoadmapStore s(file, openDb(file, false));
  // Any query fails on a file that is not SQLite; a SQLite file without our meta
  // table is not a regrip store.
  bool hasMeta = false;
  try {
    Stmt q(s.db_, "SELECT count(*) FROM sqlite_master WHERE type='table' AND name='meta'", file.string());
    hasMeta = q.step() && q.integer(0) == 1;
  } catch (const InputError&) {
    throw InputError(file.string(), "", "not a regrip roadmap store (not an SQLite database)");
  }
  if (!hasMeta) throw InputError(file.string(), "", "not a regrip roadmap store (no meta table)");
  std::string v = s.metadata("format_version");
  if (v == "1" || v == "2") {
    // Migrate in place, in one transaction: a crash leaves the old store as it was.
    Transaction t(s.db_, file.string());
    if (v == "1") exec(s.db_, kMigrate1To2, file.string());
    exec(s.db_, kMigrate2To3, file.string());
    t.commit();
    v = s.metadata("format_version");
  }
  if (v != std::to_string(kFormatVersion))
    throw InputError(file.string(), "format_version",
                     "roadmap store of format version " + (v.empty() ? std::string("(none)") : v) +
                         "; this regrip reads version " + std::to_string(kFormatVersion) + " (rebuild the roadmap)");
  return s;
}

RoadmapStore RoadmapStore::open(const std::filesystem::path& file, const std::string& scene_hash, bool create) {
  if (!std::filesystem::exists(file)) {
    if (!create) throw InputError(file.string(), "", "roadmap store not found (build one with `regrip roadmap build`)");
    // Create it whole in one transaction: schema and identity together.
    const auto tmp = std::filesystem::path(file.string() + ".tmp");
    std::filesystem::remove(tmp);
    {
      RoadmapStore s(tmp, openDb(tmp, true));
      Transaction t(s.db_, tmp.string());
      exec(s.db_, kSchema, tmp.string());
      Stmt ins(s.db_, "INSERT INTO meta(key, value) VALUES(?, ?)", tmp.string());
      for (const auto& [k, v] : std::map<std::string, std::string>{
               {"format_version", std::to_string(kFormatVersion)}, {"scene_hash", scene_hash}, {"created", nowIso()}})
        ins.bind(1, k).bind(2, v).run();
      t.commit();
    }
    std::filesystem::rename(tmp, file);  // a store either exists whole or not at all
  }
  RoadmapStore s = openForReading(file);
  const std::string h = s.metadata("scene_hash");
  if (h != scene_hash)
    throw InputError(file.string(), "scene_hash",
                     "roadmap store was built for another scene (geometry hash " + h + ", this scene's is " +
                         scene_hash + "); use another --store or rebuild");
  return s;
}

Graph RoadmapStore::loadGraph(const Metric& metric) const {
  Graph g(metric);
  Stmt v(db_, "SELECT id, px, py, pz, qw, qx, qy, qz FROM vertices ORDER BY id", file_.string());
  while (v.step()) {
    if (v.integer(0) != g.vertexCount())
      throw InputError(file_.string(), "vertices", "vertex ids are not dense (corrupt store)");
    const Configuration X({v.real(1), v.real(2), v.real(3)},
                          Eigen::Quaterniond(v.real(4), v.real(5), v.real(6), v.real(7)));
    if (!X.isValid(1e-9))
      throw InputError(file_.string(), "vertices", "vertex " + std::to_string(v.integer(0)) + " is not a valid pose");
    g.addVertex(X);
  }
  Stmt e(db_, "SELECT id, a, b FROM edges ORDER BY id", file_.string());
  while (e.step()) {
    const long long a = e.integer(1), b = e.integer(2);
    if (e.integer(0) != g.edgeCount() || a < 0 || b < 0 || a >= g.vertexCount() || b >= g.vertexCount() || a == b)
      throw InputError(file_.string(), "edges",
                       "edge " + std::to_string(e.integer(0)) + " is malformed (corrupt store)");
    g.addEdge(int(a), int(b));
  }
  return g;
}

namespace {
std::pair<long long, long long> counts(sqlite3* db, const std::string& file) {
  Stmt c(db, "SELECT (SELECT count(*) FROM vertices), (SELECT count(*) FROM edges)", file);
  c.step();
  return {c.integer(0), c.integer(1)};
}
}  // namespace

void RoadmapStore::saveGraph(const Graph& g, const std::map<std::string, std::string>& metadata) {
  Transaction t(db_, file_.string());
  const auto [nv, ne] = counts(db_, file_.string());
  REGRIP_CHECK(g.vertexCount() >= nv && g.edgeCount() >= ne, "a stored roadmap only grows");
  Stmt iv(db_, "INSERT INTO vertices(id, px, py, pz, qw, qx, qy, qz) VALUES(?,?,?,?,?,?,?,?)", file_.string());
  for (VertexId v = VertexId(nv); v < g.vertexCount(); ++v) {
    const auto& X = g.vertex(v);
    iv.bind(1, v).bind(2, X.p.x()).bind(3, X.p.y()).bind(4, X.p.z());
    iv.bind(5, X.q.w()).bind(6, X.q.x()).bind(7, X.q.y()).bind(8, X.q.z()).run();
  }
  Stmt ie(db_, "INSERT INTO edges(id, a, b, length) VALUES(?,?,?,?)", file_.string());
  Stmt stale(db_, "UPDATE vertices SET zones_stale = 1 WHERE id IN (?, ?)", file_.string());
  for (EdgeId e = EdgeId(ne); e < g.edgeCount(); ++e) {
    const auto& E = g.edge(e);
    ie.bind(1, e).bind(2, E.a).bind(3, E.b).bind(4, E.length).run();
    stale.bind(1, E.a).bind(2, E.b).run();  // z(x, g) is a minimum over x's edges
  }
  Stmt um(db_, "INSERT INTO meta(key, value) VALUES(?, ?) ON CONFLICT(key) DO UPDATE SET value = excluded.value",
          file_.string());
  for (const auto& [k, v] : metadata) {
    REGRIP_CHECK(k != "format_version" && k != "scene_hash", "store identity is fixed at creation");
    um.bind(1, k).bind(2, v).run();
  }
  t.commit();
}

LearnedCosts RoadmapStore::loadCosts() const {
  const auto [nv, ne] = counts(db_, file_.string());
  LearnedCosts c{std::vector<double>(nv, 0.0), std::vector<double>(ne, 0.0)};
  Stmt q(db_, "SELECT kind, id, cost FROM costs ORDER BY kind, id", file_.string());
  while (q.step()) {
    const std::string kind = q.text(0);
    const long long id = q.integer(1);
    const double cost = q.real(2);
    auto& table = kind == "vertex" ? c.vertex : c.edge;
    if (id < 0 || id >= (long long)table.size() || !std::isfinite(cost) || cost < 0)
      throw InputError(file_.string(), "costs",
                       kind + " cost " + std::to_string(id) + " is malformed (corrupt store; no such " + kind +
                           ", or a negative or non-finite cost)");
    table[id] = cost;
  }
  Stmt ev(db_, "SELECT source, count FROM cost_events", file_.string());
  while (ev.step())
    for (const auto& col : kEventColumns)
      if (ev.text(0) == col.source) c.events.*col.count = ev.integer(1);
  return c;
}

void RoadmapStore::saveCosts(const LearnedCosts& costs) {
  Transaction t(db_, file_.string());
  const auto [nv, ne] = counts(db_, file_.string());
  REGRIP_CHECK((long long)costs.vertex.size() <= nv && (long long)costs.edge.size() <= ne,
               "learned costs of vertices or edges the store does not hold");
  exec(db_, "DELETE FROM costs", file_.string());
  Stmt ins(db_, "INSERT INTO costs(kind, id, cost) VALUES(?, ?, ?)", file_.string());
  for (std::size_t v = 0; v < costs.vertex.size(); ++v)
    if (costs.vertex[v] != 0) ins.bind(1, std::string("vertex")).bind(2, int(v)).bind(3, costs.vertex[v]).run();
  for (std::size_t e = 0; e < costs.edge.size(); ++e)
    if (costs.edge[e] != 0) ins.bind(1, std::string("edge")).bind(2, int(e)).bind(3, costs.edge[e]).run();
  exec(db_, "DELETE FROM cost_events", file_.string());
  Stmt iev(db_, "INSERT INTO cost_events(source, count) VALUES(?, ?)", file_.string());
  for (const auto& col : kEventColumns)
    if (costs.events.*col.count != 0) iev.bind(1, std::string(col.source)).bind(2, costs.events.*col.count).run();
  t.commit();
}

LearnedCosts RoadmapStore::resetCosts() {
  Transaction t(db_, file_.string());
  LearnedCosts cleared = loadCosts();
  exec(db_, "DELETE FROM costs; DELETE FROM cost_events;", file_.string());
  t.commit();
  return cleared;
}

std::map<std::string, std::string> RoadmapStore::metadata() const {
  std::map<std::string, std::string> m;
  Stmt q(db_, "SELECT key, value FROM meta ORDER BY key", file_.string());
  while (q.step()) m[q.text(0)] = q.text(1);
  return m;
}

std::string RoadmapStore::metadata(const std::string& key, const std::string& fallback) const {
  Stmt q(db_, "SELECT value FROM meta WHERE key = ?", file_.string());
  q.bind(1, key);
  return q.step() ? q.text(0) : fallback;
}

void RoadmapStore::replaceZones(const std::vector<ZoneRecord>& zones, const std::vector<VertexId>& vertices,
                                const std::string& grasp_set_hash) {
  Transaction t(db_, file_.string());
  if (vertices.empty()) {
    exec(db_, "DELETE FROM zones", file_.string());
    exec(db_, "UPDATE vertices SET zones_stale = 0", file_.string());
  } else {
    Stmt d(db_, "DELETE FROM zones WHERE vertex = ?", file_.string());
    Stmt f(db_, "UPDATE vertices SET zones_stale = 0 WHERE id = ?", file_.string());
    for (VertexId v : vertices) {
      d.bind(1, v).run();
      f.bind(1, v).run();
    }
  }
  Stmt ins(db_, "INSERT OR REPLACE INTO zones(vertex, arm, grasp, length) VALUES(?,?,?,?)", file_.string());
  for (const auto& z : zones) ins.bind(1, z.vertex).bind(2, z.arm).bind(3, z.grasp).bind(4, z.length).run();
  Stmt um(
      db_,
      "INSERT INTO meta(key, value) VALUES('grasp_set_hash', ?) ON CONFLICT(key) DO UPDATE SET value = excluded.value",
      file_.string());
  um.bind(1, grasp_set_hash).run();
  t.commit();
}

std::vector<ZoneRecord> RoadmapStore::loadZones() const {
  std::vector<ZoneRecord> out;
  Stmt q(db_, "SELECT vertex, arm, grasp, length FROM zones ORDER BY vertex, arm, grasp", file_.string());
  while (q.step()) out.push_back({int(q.integer(0)), int(q.integer(1)), int(q.integer(2)), q.real(3)});
  return out;
}

std::vector<VertexId> RoadmapStore::verticesNeedingZones() const {
  std::vector<VertexId> out;
  Stmt q(db_, "SELECT id FROM vertices WHERE zones_stale = 1 ORDER BY id", file_.string());
  while (q.step()) out.push_back(int(q.integer(0)));
  return out;
}

}  // namespace regrip::roadmap
