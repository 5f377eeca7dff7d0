#include "regrip/roadmap/search.hpp"

#include <algorithm>
#include <queue>

namespace regrip::roadmap {

SearchResult astar(const SearchGraph& g, VertexId s, VertexId t, const WeightFn& weight, const VertexOkFn& vertex_ok,
                   double bound) {
  const int n = g.vertexCount();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, inf);
  std::vector<int> prev(n, -1), prevEdge(n, 0);
  std::vector<char> closed(n, 0);
  // Extra-edge adjacency, built once per search (a handful of edges).
  std::vector<std::vector<std::pair<int, int>>> extraAdj(n);  // (neighbour, extra index)
  for (std::size_t k = 0; k < g.extra_edges.size(); ++k) {
    extraAdj[g.extra_edges[k].a].push_back({g.extra_edges[k].b, int(k)});
    extraAdj[g.extra_edges[k].b].push_back({g.extra_edges[k].a, int(k)});
  }
  const Metric& m = g.graph.metric();
  const Configuration& goal = g.position(t);
  using Item = std::pair<double, VertexId>;  // (f = g + h, vertex)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  SearchResult r;
  if (!vertex_ok(s) || !vertex_ok(t)) return r;
  dist[s] = 0;
  open.push({m(g.position(s), goal), s});
  auto relax = [&](VertexId u, VertexId v, int edge, double length) {
    if (closed[v] || !vertex_ok(v)) return;
    const double w = weight(edge, u, v, length);
    if (!(w < inf)) return;
    const double nd = dist[u] + w;
    if (nd < dist[v] && nd <= bound) {
      dist[v] = nd;
      prev[v] = u;
      prevEdge[v] = edge;
      open.push({nd + m(g.position(v), goal), v});
    }
  };
  while (!open.empty()) {
    const auto [f, u] = open.top();
    open.pop();
    if (closed[u]) continue;
    closed[u] = 1;
    ++r.expanded;
    if (u == t) break;
    if (u < g.graph.vertexCount())
      for (const auto& [v, e] : g.graph.neighbours(u)) relax(u, v, e, g.graph.edge(e).length);
    for (const auto& [v, k] : extraAdj[u]) relax(u, v, -1 - k, g.extra_edges[k].length);
  }
  if (!(dist[t] < inf)) return r;
  r.found = true;
  r.cost = dist[t];
  for (VertexId v = t; v != -1; v = prev[v]) {
    r.vertices.push_back(v);
    if (v != s) r.edges.push_back(prevEdge[v]);
  }
  std::reverse(r.vertices.begin(), r.vertices.end());
  std::reverse(r.edges.begin(), r.edges.end());
  return r;
}

}  // namespace regrip::roadmap
