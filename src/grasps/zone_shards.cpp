#include "regrip/grasps/zone_shards.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <tuple>

#include "regrip/core/error.hpp"
#include "regrip/core/hash.hpp"
#include "regrip/roadmap/zone_shard_file.hpp"

namespace regrip::grasps {

namespace {

namespace fs = std::filesystem;
using roadmap::ZoneShardFile;

// The plan as a shard file writes it (docs/formats.md, "Zone shard").
constexpr std::pair<ZoneBuildPlan::Reason, const char*> kPlanTokens[] = {
    {ZoneBuildPlan::Reason::kUpToDate, "up_to_date"},
    {ZoneBuildPlan::Reason::kAll, "all"},
    {ZoneBuildPlan::Reason::kInputsChanged, "inputs_changed"},
    {ZoneBuildPlan::Reason::kEdgesChanged, "edges_changed"}};

const char* planToken(ZoneBuildPlan::Reason r) {
  for (const auto& [reason, token] : kPlanTokens)
    if (reason == r) return token;
  return "?";
}

/// The identity a shard carries: every shard of one build has the same values,
/// and what each means when two differ.
struct IdentityField {
  const char* key;
  const char* other;  ///< "computed for ..." when it differs
};
constexpr IdentityField kIdentity[] = {
    {"shard_count", "another number of shards"},
    {"scene_hash", "another scene"},
    {"graph_hash", "another roadmap"},
    {"robot_hash", "another robot (robot.yaml, URDF, meshes or groups file)"},
    {"grasp_set_hash", "another grasp set"},
    {"params_hash", "other zone parameters (feasibility parameters or --seed)"},
    {"inputs_hash", "other zone inputs"},
    {"plan", "another build plan (--all, or the store in another state)"},
};

std::string field(const ZoneShardFile& s, const fs::path& file, const std::string& key) {
  const auto it = s.meta.find(key);
  if (it == s.meta.end() || it->second.empty()) throw InputError(file.string(), key, "missing (corrupt shard)");
  return it->second;
}

int positiveInt(const ZoneShardFile& s, const fs::path& file, const std::string& key) {
  const std::string v = field(s, file, key);
  if (v.size() > 9 || v.find_first_not_of("0123456789") != std::string::npos || std::stoi(v) < 1)
    throw InputError(file.string(), key, "'" + v + "' is not a positive integer (corrupt shard)");
  return std::stoi(v);
}

std::string recordName(const roadmap::ZoneRecord& r) {
  return "(vertex " + std::to_string(r.vertex) + ", arm " + std::to_string(r.arm) + ", grasp " +
         std::to_string(r.grasp) + ")";
}

struct Shard {
  fs::path file;
  ZoneShardFile data;
  ZoneShard slice;
};

}  // namespace

std::string zoneGraphHash(const roadmap::Graph& graph) {
  Fnv1a h;
  h.add(std::uint64_t(graph.vertexCount()));
  for (roadmap::VertexId v = 0; v < graph.vertexCount(); ++v) {
    const Configuration& X = graph.vertex(v);
    for (double c : {X.p.x(), X.p.y(), X.p.z(), X.q.w(), X.q.x(), X.q.y(), X.q.z()}) h.add(c);
  }
  h.add(std::uint64_t(graph.edgeCount()));
  for (roadmap::EdgeId e = 0; e < graph.edgeCount(); ++e) {
    h.add(std::uint64_t(graph.edge(e).a));
    h.add(std::uint64_t(graph.edge(e).b));
  }
  return h.hex();
}

ZoneShardResult buildZoneShard(const roadmap::RoadmapStore& store, const GraspChecker& checker,
                               const roadmap::Graph& graph, const ZoneInputs& inputs, bool all,
                               const ZoneParams& params, const fs::path& out, const ZoneProgress& progress,
                               const std::atomic<bool>* cancel) {
  params.validate();
  const auto t0 = std::chrono::steady_clock::now();
  ZoneShardResult r;
  r.plan = planZoneBuild(store, graph.vertexCount(), inputs.hash, all);
  ZoneShardFile file;
  file.vertices =
      r.plan.reason == ZoneBuildPlan::Reason::kUpToDate ? std::vector<roadmap::VertexId>{} : r.plan.vertices;
  file.pairs = zonePairs(checker);
  r.tasks = file.vertices.size() * file.pairs.size();
  if (!file.vertices.empty()) {
    ZoneResult z = computeZones(checker, graph, file.vertices, params, progress, cancel);
    r.vertices_done = z.vertices_done;
    if (z.cancelled || (cancel && cancel->load())) {
      r.status = ZoneShardResult::Status::kCancelled;
      return r;
    }
    file.zones = std::move(z.records);
  }
  r.records = file.zones.size();
  for (const auto& z : file.zones) r.nonzero += z.length > 0;
  file.meta = {
      {"shard_index", std::to_string(params.shard.index)},
      {"shard_count", std::to_string(params.shard.count)},
      {"scene_hash", store.metadata("scene_hash")},
      {"graph_hash", zoneGraphHash(graph)},
      {"vertex_count", std::to_string(graph.vertexCount())},
      {"edge_count", std::to_string(graph.edgeCount())},
      {"robot_hash", inputs.robot},
      {"grasp_set_hash", inputs.grasp_set},
      {"params_hash", inputs.params},
      {"inputs_hash", inputs.hash},
      {"plan", planToken(r.plan.reason)},
      {"tasks", std::to_string(r.tasks)},
      {"seconds", std::to_string(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count())}};
  roadmap::writeZoneShardFile(out, file);
  return r;
}

ZoneMergeResult mergeZoneShards(roadmap::RoadmapStore& store, const std::vector<fs::path>& files) {
  if (files.empty()) throw InputError("", "SHARD", "no zone shard files given");
  std::vector<Shard> shards;
  for (const auto& f : files) {
    Shard s{f, roadmap::readZoneShardFile(f), {}};
    s.slice = {positiveInt(s.data, f, "shard_index"), positiveInt(s.data, f, "shard_count")};
    if (s.slice.index > s.slice.count)
      throw InputError(f.string(), "shard_index",
                       "shard " + s.slice.str() + ": the index is beyond the count (corrupt shard)");
    shards.push_back(std::move(s));
  }

  // One build: every shard the same identity as the first.
  const Shard& first = shards.front();
  for (const Shard& s : shards) {
    for (const auto& id : kIdentity) {
      const std::string a = field(first.data, first.file, id.key), b = field(s.data, s.file, id.key);
      if (a != b)
        throw InputError(s.file.string(), id.key,
                         std::string("computed for ") + id.other + " than " + first.file.string() + " (" + b +
                             " here, " + a + " there): shards of one build share it; nothing merged");
    }
    if (s.data.vertices != first.data.vertices)
      throw InputError(
          s.file.string(), "vertices",
          "the build's vertices differ from " + first.file.string() + "'s (corrupt shard); nothing merged");
    if (s.data.pairs != first.data.pairs)
      throw InputError(
          s.file.string(), "pairs",
          "the build's (arm, grasp) pairs differ from " + first.file.string() + "'s (corrupt shard); nothing merged");
  }
  const int n = first.slice.count;
  // Each of the N exactly once.
  std::map<int, const Shard*> by_index;
  for (const Shard& s : shards) {
    const auto [it, fresh] = by_index.emplace(s.slice.index, &s);
    if (!fresh)
      throw InputError(s.file.string(), "shard_index",
                       "shard " + s.slice.str() + " given twice (" + it->second->file.string() + " and " +
                           s.file.string() + "); nothing merged");
  }
  if (int(by_index.size()) != n) {
    std::string missing;
    int count = 0;
    for (int i = 1; i <= n; ++i)
      if (!by_index.count(i)) {
        missing += (count++ ? ", " : "") + ZoneShard{i, n}.str();
      }
    throw InputError(first.file.string(), "shard_count",
                     "a build of " + std::to_string(n) + " shards; missing " + missing +
                         ": a merge needs every shard (nothing merged; the store keeps its zones)");
  }

  // The store the shards were computed from.
  const std::string scene = field(first.data, first.file, "scene_hash");
  if (store.metadata("scene_hash") != scene)
    throw InputError(first.file.string(), "scene_hash",
                     "computed for another scene than the store " + store.file().string() + "'s (" + scene + " here, " +
                         store.metadata("scene_hash") + " there); nothing merged");
  // The metric does not enter the graph hash (edge endpoints, not lengths).
  const roadmap::Graph graph = store.loadGraph(Metric(1.0));
  const std::string graph_hash = zoneGraphHash(graph);
  if (graph_hash != field(first.data, first.file, "graph_hash"))
    throw InputError(first.file.string(), "graph_hash",
                     "computed on another roadmap than the one in " + store.file().string() + " (graph hash " +
                         field(first.data, first.file, "graph_hash") + " here, " + graph_hash +
                         " there: the roadmap changed since?); build the shards again; nothing merged");

  // Each shard holds exactly its slice of the build's tasks, and no record is in two.
  const auto& vertices = first.data.vertices;
  const auto& pairs = first.data.pairs;
  const std::set<roadmap::VertexId> in_plan(vertices.begin(), vertices.end());
  std::map<std::pair<int, int>, std::size_t> pair_index;
  for (std::size_t p = 0; p < pairs.size(); ++p) pair_index[{pairs[p].arm, pairs[p].grasp}] = p;
  std::map<std::tuple<int, int, int>, const Shard*> owner;
  std::vector<roadmap::ZoneRecord> records;
  for (const Shard& s : shards) {
    std::size_t expected = 0;
    for (roadmap::VertexId v : vertices)
      for (std::size_t p = 0; p < pairs.size(); ++p) expected += s.slice.contains(v, p);
    for (const auto& z : s.data.zones) {
      const auto p = pair_index.find({z.arm, z.grasp});
      if (!in_plan.count(z.vertex) || p == pair_index.end() || !s.slice.contains(z.vertex, p->second))
        throw InputError(s.file.string(), "zones",
                         "record " + recordName(z) + " is not in shard " + s.slice.str() +
                             "'s slice of the build (corrupt shard); nothing merged");
      const auto [it, fresh] = owner.emplace(std::make_tuple(z.vertex, z.arm, z.grasp), &s);
      if (!fresh)
        throw InputError(s.file.string(), "zones",
                         "record " + recordName(z) + " is also in " + it->second->file.string() +
                             ": the shards overlap; nothing merged");
      records.push_back(z);
    }
    if (s.data.zones.size() != expected)
      throw InputError(s.file.string(), "zones",
                       "holds " + std::to_string(s.data.zones.size()) + " of the " + std::to_string(expected) +
                           " records of shard " + s.slice.str() + " (a truncated shard?); nothing merged");
  }

  ZoneMergeResult out;
  out.shards = n;
  out.inputs_hash = field(first.data, first.file, "inputs_hash");
  out.vertices = vertices.size();
  const std::string plan_token = field(first.data, first.file, "plan");
  bool known = false;
  for (const auto& [reason, token] : kPlanTokens)
    if (plan_token == token) {
      out.reason = reason;
      known = true;
    }
  if (!known) throw InputError(first.file.string(), "plan", "unknown plan '" + plan_token + "' (corrupt shard)");
  if (out.reason == ZoneBuildPlan::Reason::kUpToDate) return out;
  const ZoneBuildPlan plan{out.reason, vertices};
  if (!plan.everyVertex()) {
    // Planned for the vertices whose edges had changed, on top of the store's
    // zones for these inputs: those must still be there, and nothing else stale.
    const auto stale = store.verticesNeedingZones();
    const bool same_inputs = store.metadata(kZoneInputsKey) == out.inputs_hash;
    if (!same_inputs || !std::includes(in_plan.begin(), in_plan.end(), stale.begin(), stale.end()))
      throw InputError(first.file.string(), "plan",
                       "planned for the " + std::to_string(vertices.size()) +
                           " vertices whose edges had changed, but " + store.file().string() +
                           "'s zones have changed since (" +
                           (same_inputs ? "other vertices are stale" : "computed for other inputs") +
                           "); build the shards again; nothing merged");
  }
  std::sort(records.begin(), records.end(), [](const roadmap::ZoneRecord& a, const roadmap::ZoneRecord& b) {
    return std::tie(a.vertex, a.arm, a.grasp) < std::tie(b.vertex, b.arm, b.grasp);
  });
  store.replaceZones(records, plan.everyVertex() ? std::vector<roadmap::VertexId>{} : vertices, out.inputs_hash);
  out.status = ZoneMergeResult::Status::kMerged;
  out.records = records.size();
  for (const auto& z : records) out.nonzero += z.length > 0;
  return out;
}

}  // namespace regrip::grasps
