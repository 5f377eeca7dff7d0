#include "regrip/roadmap/learned_costs.hpp"

#include "regrip/core/error.hpp"

namespace regrip::roadmap {

LearnedCosts LearnedCosts::zeros(const Graph& graph) {
  return {std::vector<double>(graph.vertexCount(), 0.0), std::vector<double>(graph.edgeCount(), 0.0)};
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

}  // namespace regrip::roadmap
