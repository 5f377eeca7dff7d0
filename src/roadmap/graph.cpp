#include "regrip/roadmap/graph.hpp"

#include <algorithm>
#include <numeric>

#include "regrip/core/error.hpp"

namespace regrip::roadmap {

VertexId Graph::addVertex(const Configuration& X) {
  REGRIP_CHECK(X.isValid(1e-6), "vertex configuration must be finite with a unit quaternion");
  vertices_.push_back(X);
  adjacency_.emplace_back();
  return VertexId(vertices_.size() - 1);
}

EdgeId Graph::addEdge(VertexId a, VertexId b) {
  REGRIP_CHECK(a != b, "no self loops");
  REGRIP_CHECK(a >= 0 && b >= 0 && a < vertexCount() && b < vertexCount(), "edge endpoints must exist");
  if (auto e = findEdge(a, b)) return *e;
  const EdgeId e = EdgeId(edges_.size());
  edges_.push_back({a, b, metric_(vertices_[a], vertices_[b])});
  adjacency_[a].push_back({b, e});
  adjacency_[b].push_back({a, e});
  return e;
}

std::optional<EdgeId> Graph::findEdge(VertexId a, VertexId b) const {
  const auto& small = adjacency_[a].size() <= adjacency_[b].size() ? adjacency_[a] : adjacency_[b];
  const VertexId other = &small == &adjacency_[a] ? b : a;
  for (const auto& [n, e] : small)
    if (n == other) return e;
  return std::nullopt;
}

std::vector<VertexId> Graph::near(const Configuration& X, double radius) const {
  std::vector<std::pair<double, VertexId>> d;
  for (VertexId v = 0; v < vertexCount(); ++v) {
    const double dv = metric_(X, vertices_[v]);
    if (dv <= radius) d.push_back({dv, v});
  }
  std::sort(d.begin(), d.end());
  std::vector<VertexId> out;
  out.reserve(d.size());
  for (const auto& [_, v] : d) out.push_back(v);
  return out;
}

std::vector<VertexId> Graph::nearestK(const Configuration& X, int k) const {
  std::vector<std::pair<double, VertexId>> d;
  d.reserve(vertices_.size());
  for (VertexId v = 0; v < vertexCount(); ++v) d.push_back({metric_(X, vertices_[v]), v});
  const std::size_t n = std::min<std::size_t>(std::max(k, 0), d.size());
  std::partial_sort(d.begin(), d.begin() + n, d.end());
  std::vector<VertexId> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(d[i].second);
  return out;
}

std::vector<int> Graph::components() const {
  // Union-find with path halving.
  std::vector<int> parent(vertices_.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& e : edges_) {
    const int ra = find(e.a), rb = find(e.b);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  }
  std::vector<int> label(vertices_.size(), -1), out(vertices_.size());
  int next = 0;
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    const int r = find(int(v));
    if (label[r] < 0) label[r] = next++;
    out[v] = label[r];
  }
  return out;
}

int Graph::componentCount() const {
  const auto c = components();
  return c.empty() ? 0 : *std::max_element(c.begin(), c.end()) + 1;
}

}  // namespace regrip::roadmap
