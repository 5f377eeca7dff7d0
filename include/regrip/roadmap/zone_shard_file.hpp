#pragma once
// A zone shard file: the zone records one machine computed for its slice of a
// zones build, apart from the store (docs/formats.md, "Zone shard"; the slices
// and their merge are grasps/zone_shards.hpp). One small SQLite file, so lengths
// are kept bit for bit (8-byte IEEE doubles). This layer reads and writes the
// tables; what the metadata means, and whether shards fit together and into a
// store, is the grasps layer's.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "regrip/roadmap/graph.hpp"
#include "regrip/roadmap/store.hpp"

namespace regrip::roadmap {

/// One (arm, grasp) pair of a zones build, in the order of its tasks.
struct ArmGrasp {
  int arm;
  int grasp;
  bool operator==(const ArmGrasp&) const = default;
};

struct ZoneShardFile {
  /// The `format` metadata of every shard file this regrip writes and reads.
  static constexpr const char* kFormat = "regrip-zone-shard/1";
  std::map<std::string, std::string> meta;  ///< identity and bookkeeping (never `format`: written by the writer)
  std::vector<VertexId> vertices;           ///< the build's vertices, in order (every shard of a build the same)
  std::vector<ArmGrasp> pairs;              ///< the build's (arm, grasp) pairs, in task order
  std::vector<ZoneRecord> zones;            ///< this shard's records, sorted by (vertex, arm, grasp)
};

/// Writes `shard` to `file` whole or not at all (a temporary file renamed over
/// `file`, which is replaced when it exists).
/// @throws InputError when the file cannot be written.
void writeZoneShardFile(const std::filesystem::path& file, const ZoneShardFile& shard);

/// @throws InputError naming the file (and the field) when it is missing, not
/// SQLite, not a zone shard, of another format version, or holds a malformed row
/// (a negative id, a non-finite or negative length, the same record twice).
ZoneShardFile readZoneShardFile(const std::filesystem::path& file);

}  // namespace regrip::roadmap
