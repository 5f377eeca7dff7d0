#include "regrip/grasps/zone_store.hpp"

#include <numeric>

#include "regrip/core/error.hpp"
#include "regrip/core/hash.hpp"

namespace regrip::grasps {

namespace {

// The robot: robot.yaml (its name, files and base pose), then its description (the
// URDF, its meshes, the groups file, the SRDF), then the pose as loaded.
void addRobot(Fnv1a& h, const PuzzleRobot& robot) {
  h.addFile(robot.file);
  robot::addDescription(h, *robot.model);
  // The pose as loaded (robot.yaml's text covers it too; a pose given otherwise is covered here).
  for (double v : {robot.X_WR.p.x(), robot.X_WR.p.y(), robot.X_WR.p.z(), robot.X_WR.q.w(), robot.X_WR.q.x(),
                   robot.X_WR.q.y(), robot.X_WR.q.z()})
    h.add(v);
}

void addParams(Fnv1a& h, const FeasibilityParams& f, const ZoneParams& z) {
  const robot::IkParams& ik = f.ik;
  for (double v : {ik.position_tolerance, ik.orientation_tolerance, ik.max_joint_step, ik.initial_damping}) h.add(v);
  for (int v : {ik.max_iterations, ik.max_attempts, f.collision_free_attempts}) h.add(std::uint64_t(v));
  h.add(z.seed);
}

}  // namespace

ZoneInputs zoneInputs(const PuzzleRobot& robot, const FeasibilityParams& f, const ZoneParams& z) {
  Fnv1a all, rh, ph;
  // The order of the parts in the whole is the one stores have recorded since the
  // hash covered them (grasp set, robot, parameters): changing it would recompute
  // every store's zones once.
  all.add(robot.grasps.hash());
  addRobot(all, robot);
  addParams(all, f, z);
  addRobot(rh, robot);
  addParams(ph, f, z);
  return {rh.hex(), robot.grasps.hash(), ph.hex(), all.hex()};
}

std::string zoneInputsHash(const PuzzleRobot& robot, const FeasibilityParams& f, const ZoneParams& z) {
  return zoneInputs(robot, f, z).hash;
}

const char* toString(ZoneBuildPlan::Reason r) {
  switch (r) {
    case ZoneBuildPlan::Reason::kUpToDate:
      return "up to date";
    case ZoneBuildPlan::Reason::kAll:
      return "all vertices, as asked";
    case ZoneBuildPlan::Reason::kInputsChanged:
      return "all vertices: no zones yet, or the grasp set / robot / parameters changed";
    case ZoneBuildPlan::Reason::kEdgesChanged:
      return "vertices whose edges changed";
  }
  return "?";
}

ZoneBuildPlan planZoneBuild(const roadmap::RoadmapStore& store, int vertex_count, const std::string& inputs_hash,
                            bool all) {
  ZoneBuildPlan plan;
  if (all || store.metadata(kZoneInputsKey) != inputs_hash) {
    plan.reason = all ? ZoneBuildPlan::Reason::kAll : ZoneBuildPlan::Reason::kInputsChanged;
    plan.vertices.resize(std::size_t(std::max(0, vertex_count)));
    std::iota(plan.vertices.begin(), plan.vertices.end(), 0);
    return plan;
  }
  plan.vertices = store.verticesNeedingZones();
  plan.reason = plan.vertices.empty() ? ZoneBuildPlan::Reason::kUpToDate : ZoneBuildPlan::Reason::kEdgesChanged;
  return plan;
}

ZoneBuildResult buildZones(roadmap::RoadmapStore& store, const GraspChecker& checker, const roadmap::Graph& graph,
                           const std::string& inputs_hash, bool all, const ZoneParams& params,
                           const ZoneProgress& progress, const std::atomic<bool>* cancel) {
  REGRIP_CHECK(params.shard.whole(), "buildZones stores the whole build; a shard goes to buildZoneShard");
  ZoneBuildResult out;
  out.plan = planZoneBuild(store, graph.vertexCount(), inputs_hash, all);
  if (out.plan.reason == ZoneBuildPlan::Reason::kUpToDate) return out;
  // replaceZones takes "no vertices" for "all of them".
  const std::vector<roadmap::VertexId> replaced =
      out.plan.everyVertex() ? std::vector<roadmap::VertexId>{} : out.plan.vertices;
  if (out.plan.vertices.empty()) {  // every vertex of an empty graph
    store.replaceZones({}, {}, inputs_hash);
    out.status = ZoneBuildResult::Status::kBuilt;
    return out;
  }
  const ZoneResult r = computeZones(checker, graph, replaced, params, progress, cancel);
  out.vertices_done = r.vertices_done;
  if (r.cancelled || (cancel && cancel->load())) {
    out.status = ZoneBuildResult::Status::kCancelled;
    return out;
  }
  store.replaceZones(r.records, replaced, inputs_hash);
  out.status = ZoneBuildResult::Status::kBuilt;
  out.records = r.records.size();
  for (const auto& z : r.records) out.nonzero += z.length > 0;
  return out;
}

}  // namespace regrip::grasps
