#pragma once
// A* over the roadmap, with the edge weights supplied by the caller (lazy planning
// flags edges unusable by returning infinity) and optional extra vertices (a
// query's start and goal, joined to the roadmap without copying it).
#include <functional>
#include <limits>
#include <vector>

#include "regrip/roadmap/graph.hpp"

namespace regrip::roadmap {

/// An edge of the search: to `to`, weight `w`; `edge` is the roadmap edge id, or
/// -1 - k for the k-th extra edge.
struct Arc {
  VertexId to;
  double w;
  int edge;
};

struct SearchGraph {
  const Graph& graph;
  /// Extra vertices have ids graph.vertexCount() + i and positions extra[i].
  std::vector<Configuration> extra_vertices;
  /// Extra edges, both directions, as (a, b, length).
  struct ExtraEdge {
    VertexId a, b;
    double length;
  };
  std::vector<ExtraEdge> extra_edges;

  int vertexCount() const { return graph.vertexCount() + int(extra_vertices.size()); }
  const Configuration& position(VertexId v) const {
    return v < graph.vertexCount() ? graph.vertex(v) : extra_vertices[v - graph.vertexCount()];
  }
};

struct SearchResult {
  bool found = false;
  std::vector<VertexId> vertices;  ///< start ... goal
  std::vector<int> edges;          ///< Arc::edge of each step
  double cost = 0;
  int expanded = 0;
};

/// Weight of traversing `edge` (Arc::edge convention) from `from` to `to` whose
/// straight length is `length`; infinity = unusable.
using WeightFn = std::function<double(int edge, VertexId from, VertexId to, double length)>;
/// Whether a vertex may be entered at all.
using VertexOkFn = std::function<bool(VertexId)>;

/// A* from s to t; the heuristic is the metric distance to t, admissible when
/// every weight is at least the edge's length. Search stops past `bound`.
SearchResult astar(const SearchGraph& g, VertexId s, VertexId t, const WeightFn& weight, const VertexOkFn& vertex_ok,
                   double bound = std::numeric_limits<double>::infinity());

}  // namespace regrip::roadmap
