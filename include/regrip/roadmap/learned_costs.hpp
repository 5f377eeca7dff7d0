#pragma once
// The costs learned on a roadmap (paper section III-C), apart from the roadmap
// itself: the graph is geometry only and stays read-only while planning, so
// several planners (or threads) can plan on one roadmap, each with its own
// LearnedCosts, and a benchmark can start every run from fresh costs by copying
// this small table instead of the graph.
//
// vertex[v] is c(v) of vertex v, edge[e] the learned cost of edge e (our extension
// of the paper's vertex costs, see object_planning/lazy_planner.hpp); both in
// metric units of path length, never negative. Ids are the graph's dense ids. The
// store keeps the table in its own `costs` table (docs/formats.md).
#include <vector>

#include "regrip/roadmap/graph.hpp"

namespace regrip::roadmap {

struct LearnedCosts {
  std::vector<double> vertex;  ///< c(v), one per vertex id
  std::vector<double> edge;    ///< cost of edge e, one per edge id

  /// All zeros, sized for `graph` (nothing learned yet: paper Table I).
  static LearnedCosts zeros(const Graph& graph);
  /// Extends with zeros to the size of `graph`, after the graph grew (graphs only
  /// grow: vertices and edges are never removed). @throws std::logic_error when the
  /// table is larger than the graph (costs of another roadmap).
  void resizeFor(const Graph& graph);
  /// Whether the table has exactly one entry per vertex and per edge of `graph`.
  bool fits(const Graph& graph) const;
};

}  // namespace regrip::roadmap
