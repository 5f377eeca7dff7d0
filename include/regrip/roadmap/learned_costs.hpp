#pragma once
// The costs learned on a roadmap (paper section III-C), apart from the roadmap
// itself: the graph is geometry only and stays read-only while planning, so
// several planners (or threads) can plan on one roadmap, each with its own
// LearnedCosts, and a benchmark can start every run from fresh costs by copying
// this small table instead of the graph.
//
// vertex[v] is c(v) of vertex v, edge[e] the learned cost of edge e (our extension
// of the paper's vertex costs, see object_planning/lazy_planner.hpp and
// docs/learning.md); both in metric units of path length, never negative. Ids are
// the graph's dense ids. `events` counts the bumps and unbumps that made them, by
// source. The store keeps the table in its own `costs` table and the counts in
// `cost_events` (docs/formats.md).
#include <vector>

#include "regrip/roadmap/graph.hpp"

namespace regrip::roadmap {

/// Where a cost bump or unbump came from (docs/learning.md).
enum class CostSource {
  kLazyInvalid,  ///< bump: an invalid vertex or edge state found by the lazy planner (III-C)
  kLazyValid,    ///< unbump: a vertex of the lazy planner's valid candidate (III-C)
  kDeadEnd,      ///< bump: a dead end of the grasp search, or a failed extraction (III-D)
  kPlan,         ///< unbump: an evenly spaced point of a completed plan's path (III-D)
  kUntracked,    ///< not counted: scratch copies (alternative paths), hand-made costs
};

/// How many bumps and unbumps of each source the costs have seen.
struct CostEvents {
  long long lazy_bumps = 0;      ///< CostSource::kLazyInvalid
  long long lazy_unbumps = 0;    ///< CostSource::kLazyValid
  long long dead_end_bumps = 0;  ///< CostSource::kDeadEnd
  long long plan_unbumps = 0;    ///< CostSource::kPlan

  /// Counts one event of `source` (kUntracked counts nowhere).
  void count(CostSource source);
  long long total() const { return lazy_bumps + lazy_unbumps + dead_end_bumps + plan_unbumps; }
  bool operator==(const CostEvents&) const = default;
};

struct LearnedCosts {
  std::vector<double> vertex;  ///< c(v), one per vertex id
  std::vector<double> edge;    ///< cost of edge e, one per edge id
  CostEvents events;           ///< what made them

  /// All zeros, sized for `graph` (nothing learned yet: paper Table I).
  static LearnedCosts zeros(const Graph& graph);
  /// Extends with zeros to the size of `graph`, after the graph grew (graphs only
  /// grow: vertices and edges are never removed). @throws std::logic_error when the
  /// table is larger than the graph (costs of another roadmap).
  void resizeFor(const Graph& graph);
  /// Whether the table has exactly one entry per vertex and per edge of `graph`.
  bool fits(const Graph& graph) const;
};

/// Count, maximum and sum of the non-zero entries of one cost table (for
/// `regrip roadmap info`).
struct CostSummary {
  int nonzero = 0;
  double max = 0, sum = 0;
};
CostSummary summarize(const std::vector<double>& costs);

}  // namespace regrip::roadmap
