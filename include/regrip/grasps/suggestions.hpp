#pragma once
// Grasp suggestions (paper section III-B): at an object configuration y (on the
// planned path, not necessarily a roadmap vertex), with N_k(y) the k nearest
// roadmap vertices,
//   s(x, g, y) = z(x, g) / (1 + d(x, y)),     s(g, y) = max over x in N_k(y) of s(x, g, y),
// and grasps are tried in descending s(g, y), the first m before any other
// (paper section III-D).
#include <vector>

#include "regrip/roadmap/graph.hpp"
#include "regrip/roadmap/store.hpp"

namespace regrip::grasps {

struct GraspSelectionParams {
  int k = 5;  ///< nearest roadmap vertices consulted (paper: 5)
  int m = 8;  ///< grasps tested for the longest continuation before any other (paper: 8; 0 = all)
  /// @throws std::logic_error unless k >= 1 and m >= 0.
  void validate() const;
};

/// z(x, g) for every vertex, arm and grasp, dense (0 where nothing is stored).
class ZoneTable {
 public:
  ZoneTable(int vertices, int arms, int grasps);
  /// @throws std::logic_error on a record outside the table.
  static ZoneTable fromRecords(const std::vector<roadmap::ZoneRecord>& records, int vertices, int arms, int grasps);
  double at(roadmap::VertexId v, int arm, int grasp) const { return z_[index(v, arm, grasp)]; }
  void set(roadmap::VertexId v, int arm, int grasp, double z) { z_[index(v, arm, grasp)] = z; }
  int vertexCount() const { return vertices_; }
  int armCount() const { return arms_; }
  int graspCount() const { return grasps_; }

 private:
  std::size_t index(roadmap::VertexId v, int arm, int grasp) const;
  int vertices_, arms_, grasps_;
  std::vector<double> z_;
};

struct Suggestion {
  int arm;
  int grasp;
  double strength;  ///< s(g, y)
};

/// s(g, y) for every grasp of `arm` (every arm when arm < 0), sorted by descending
/// strength; ties by arm, then grasp index (deterministic). Zero strengths included.
std::vector<Suggestion> suggestGrasps(const roadmap::Graph& graph, const ZoneTable& zones, const Configuration& y,
                                      const GraspSelectionParams& params = {}, int arm = -1);

}  // namespace regrip::grasps
