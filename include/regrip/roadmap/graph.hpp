#pragma once
// The object roadmap (paper section III-A): vertices are configurations of the
// movable object, edges are straight motions (core/interpolation.hpp) checked valid
// against the fixed object, weighted by their length under the Metric. The graph
// is geometry only: the costs learning raises and lowers (paper section III-C)
// live apart, in roadmap/learned_costs.hpp, so a graph is read-only while planning.
// Vertex and edge ids are dense indices, stable for the life of the graph
// (vertices are never removed; the store keeps the same ids).
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "regrip/core/configuration.hpp"
#include "regrip/core/metric.hpp"

namespace regrip::roadmap {

using VertexId = int;
using EdgeId = int;

struct Edge {
  VertexId a, b;
  double length;  ///< metric length of the straight motion a -> b
};

class Graph {
 public:
  explicit Graph(Metric metric) : metric_(metric) {}

  const Metric& metric() const { return metric_; }
  int vertexCount() const { return int(vertices_.size()); }
  int edgeCount() const { return int(edges_.size()); }
  const Configuration& vertex(VertexId v) const { return vertices_[v]; }
  const std::vector<Configuration>& vertices() const { return vertices_; }
  const Edge& edge(EdgeId e) const { return edges_[e]; }
  const std::vector<Edge>& edges() const { return edges_; }
  /// (neighbour, edge id) pairs of v.
  const std::vector<std::pair<VertexId, EdgeId>>& neighbours(VertexId v) const { return adjacency_[v]; }

  VertexId addVertex(const Configuration& X);
  /// Adds the edge a-b (no check of validity; callers check). Returns the
  /// existing edge if a-b is already there. @throws std::logic_error if a == b.
  EdgeId addEdge(VertexId a, VertexId b);
  std::optional<EdgeId> findEdge(VertexId a, VertexId b) const;

  /// Vertices within `radius` of X, nearest first (linear scan: roadmaps here
  /// have thousands of vertices, not millions; a scan is exact and fast enough).
  std::vector<VertexId> near(const Configuration& X, double radius) const;
  /// The k nearest vertices to X, nearest first.
  std::vector<VertexId> nearestK(const Configuration& X, int k) const;

  /// Connected component label of every vertex (labels 0..n-1, by smallest vertex).
  std::vector<int> components() const;
  int componentCount() const;

 private:
  Metric metric_;
  std::vector<Configuration> vertices_;
  std::vector<Edge> edges_;
  std::vector<std::vector<std::pair<VertexId, EdgeId>>> adjacency_;
};

}  // namespace regrip::roadmap
