#include "regrip/roadmap/learned_costs.hpp"

#include <algorithm>

#include "regrip/core/error.hpp"

namespace regrip::roadmap {

void CostEvents::count(CostSource source) {
  switch (source) {
    case CostSource::kLazyInvalid:
      ++lazy_bumps;
      return;
    case CostSource::kLazyValid:
      ++lazy_unbumps;
      return;
    case CostSource::kDeadEnd:
      ++dead_end_bumps;
      return;
    case CostSource::kPlan:
      ++plan_unbumps;
      return;
    case CostSource::kUntracked:
      return;
  }
}

LearnedCosts LearnedCosts::zeros(const Graph& graph) {
  return {std::vector<double>(graph.vertexCount(), 0.0), std::vector<double>(graph.edgeCount(), 0.0), {}};
}

void LearnedCosts::resizeFor(const Graph& graph) {
  REGRIP_CHECK(int(vertex.size()) <= graph.vertexCount() && int(edge.size()) <= graph.edgeCount(),
               "learned costs of a larger roadmap than this one");
  vertex.resize(graph.vertexCount(), 0.0);
  edge.resize(graph.edgeCount(), 0.0);
}

bool LearnedCosts::fits(const Graph& graph) const {
  return int(vertex.size()) == graph.vertexCount() && int(edge.size()) == graph.edgeCount();
}

CostSummary summarize(const std::vector<double>& costs) {
  CostSummary s;
  for (double c : costs)
    if (c > 0) {
      ++s.nonzero;
      s.max = std::max(s.max, c);
      s.sum += c;
    }
  return s;
}

}  // namespace regrip::roadmap
