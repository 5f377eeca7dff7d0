#include "regrip/grasps/suggestions.hpp"

#include <algorithm>

#include "regrip/core/error.hpp"

namespace regrip::grasps {

void GraspSelectionParams::validate() const {
  REGRIP_CHECK(k >= 1, "k (nearest vertices) must be at least 1");
  REGRIP_CHECK(m >= 0, "m (grasps tested first) must be >= 0");
}

ZoneTable::ZoneTable(int vertices, int arms, int grasps)
    : vertices_(vertices), arms_(arms), grasps_(grasps), z_(std::size_t(vertices) * arms * grasps, 0.0) {
  REGRIP_CHECK(vertices >= 0 && arms >= 0 && grasps >= 0, "table sizes must be >= 0");
}

std::size_t ZoneTable::index(roadmap::VertexId v, int arm, int grasp) const {
  REGRIP_CHECK(v >= 0 && v < vertices_ && arm >= 0 && arm < arms_ && grasp >= 0 && grasp < grasps_,
               "zone index out of range");
  return (std::size_t(v) * arms_ + arm) * grasps_ + grasp;
}

ZoneTable ZoneTable::fromRecords(const std::vector<roadmap::ZoneRecord>& records, int vertices, int arms, int grasps) {
  ZoneTable t(vertices, arms, grasps);
  for (const auto& r : records) t.set(r.vertex, r.arm, r.grasp, r.length);
  return t;
}

std::vector<Suggestion> suggestGrasps(const roadmap::Graph& graph, const ZoneTable& zones, const Configuration& y,
                                      const GraspSelectionParams& params, int arm) {
  params.validate();
  REGRIP_CHECK(zones.vertexCount() == graph.vertexCount(), "zone table of another roadmap");
  const std::vector<roadmap::VertexId> near = graph.nearestK(y, params.k);
  std::vector<double> d(near.size());
  for (std::size_t i = 0; i < near.size(); ++i) d[i] = graph.metric()(graph.vertex(near[i]), y);
  std::vector<Suggestion> out;
  for (int a = 0; a < zones.armCount(); ++a) {
    if (arm >= 0 && a != arm) continue;
    for (int g = 0; g < zones.graspCount(); ++g) {
      double s = 0;
      for (std::size_t i = 0; i < near.size(); ++i) s = std::max(s, zones.at(near[i], a, g) / (1.0 + d[i]));
      out.push_back({a, g, s});
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Suggestion& p, const Suggestion& q) { return p.strength > q.strength; });
  return out;
}

}  // namespace regrip::grasps
