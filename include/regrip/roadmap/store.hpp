#pragma once
// The roadmap store: one SQLite file holding a roadmap (vertices, edges), the
// costs learned on it (their own table, roadmap/learned_costs.hpp), its grasp
// zones and metadata (format version, the hash of the scene it was built for,
// build parameters, seed, build time); schema in docs/formats.md. Every update is
// one transaction, so a crash or Ctrl-C mid-growth leaves the last committed
// roadmap intact. A store of an unknown format version, or built for another
// scene, is refused with an InputError naming the file and the field; a store of
// version 1 (costs as columns of vertices and edges) or 2 (no counts of bumps and
// unbumps) is migrated in place on open, in one transaction.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "regrip/roadmap/graph.hpp"
#include "regrip/roadmap/learned_costs.hpp"

struct sqlite3;

namespace regrip::roadmap {

/// z(x, g) for one roadmap vertex, one arm and one grasp of that arm's set
/// (paper section III-B): how far [metric units] grasp g can be used along every
/// edge leaving x (the minimum over those edges); 0 where g is infeasible at x.
struct ZoneRecord {
  VertexId vertex;
  int arm;    ///< index into the robot's arm groups
  int grasp;  ///< index into the grasp set
  double length;
};

class RoadmapStore {
 public:
  static constexpr int kFormatVersion = 3;

  /// Opens the store for the scene with `scene_hash`; creates it when missing and
  /// `create` is true. A version-1 or -2 store is migrated to version 3 first
  /// (lossless; a version-2 store's event counts start at 0).
  /// @throws InputError when the file is not a regrip store, is of another format
  /// version, or was built for another scene.
  static RoadmapStore open(const std::filesystem::path& file, const std::string& scene_hash, bool create);
  /// Opens an existing store whatever its scene (for `roadmap info`).
  static RoadmapStore openForReading(const std::filesystem::path& file);

  RoadmapStore(RoadmapStore&&) noexcept;
  RoadmapStore& operator=(RoadmapStore&&) noexcept;
  ~RoadmapStore();

  const std::filesystem::path& file() const { return file_; }
  Graph loadGraph(const Metric& metric) const;
  /// Writes the vertices and edges of `graph` not yet in the store (ids must
  /// extend the stored ones: graphs only grow), plus the given metadata, in one
  /// transaction. Learned costs are untouched (new vertices and edges cost 0).
  void saveGraph(const Graph& graph, const std::map<std::string, std::string>& metadata = {});
  /// The learned costs, one entry per stored vertex and edge (0 where none was
  /// saved), and the counts of the events that made them.
  /// @throws InputError for a cost of a missing vertex or edge, or a negative one.
  LearnedCosts loadCosts() const;
  /// Replaces all learned costs and their event counts (learning, paper Table II)
  /// in one transaction. Entries past `costs`' size count as 0.
  /// @throws std::logic_error for costs of vertices or edges the store does not hold.
  void saveCosts(const LearnedCosts& costs);
  /// Forgets every learned cost and event count in one transaction, keeping the
  /// graph, the zones and the metadata; returns what was cleared.
  LearnedCosts resetCosts();

  std::map<std::string, std::string> metadata() const;
  std::string metadata(const std::string& key, const std::string& fallback = "") const;

  /// Replaces the zones of the given vertices (all of them when `vertices` is
  /// empty) by `zones`, and records `grasp_set_hash`, in one transaction.
  void replaceZones(const std::vector<ZoneRecord>& zones, const std::vector<VertexId>& vertices,
                    const std::string& grasp_set_hash);
  std::vector<ZoneRecord> loadZones() const;
  /// Vertices whose edges changed since zones were last computed for them.
  std::vector<VertexId> verticesNeedingZones() const;

 private:
  RoadmapStore(std::filesystem::path file, sqlite3* db);
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
};

}  // namespace regrip::roadmap
