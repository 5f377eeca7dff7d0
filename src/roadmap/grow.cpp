#include "regrip/roadmap/grow.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include "regrip/core/error.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"
#include "regrip/roadmap/search.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::roadmap {

const char* toString(NarrowPassage n) { return n == NarrowPassage::kRelaxation ? "relaxation" : "none"; }

NarrowPassage narrowPassageFromName(const std::string& name, const std::string& field) {
  if (name == "none") return NarrowPassage::kNone;
  if (name == "relaxation") return NarrowPassage::kRelaxation;
  throw InputError("", field, "unknown narrow-passage method '" + name + "' (known: none, relaxation)");
}

void GrowParams::validate() const {
  auto pos = [](double v, const char* f) {
    if (!(v > 0) || !std::isfinite(v)) throw InputError("", f, "must be a positive number");
  };
  if (radius) pos(*radius, "radius");
  pos(cycle_factor, "cycle_factor");
  pos(planner_time_s, "planner_time_s");
  if (cycle_factor < 1) throw InputError("", "cycle_factor", "must be at least 1");
  if (max_near < 1) throw InputError("", "max_near", "must be at least 1");
  if (narrow_passage == NarrowPassage::kRelaxation) relaxation.validate();
}

GrowParams GrowParams::resolved(double metric_length) const {
  GrowParams p = *this;
  if (!p.radius) p.radius = 0.06 * scene::lengthScale(metric_length);  // 1.2 L
  return p;
}

RoadmapGrower::RoadmapGrower(const collision::CollisionWorld& world, GrowParams params)
    : world_(world), params_(params.resolved(world.metric().L())) {
  params_.validate();
  params_.relaxation.planner = params_.planner;
}

RoadmapGrower::~RoadmapGrower() = default;

const RelaxationLadder& RoadmapGrower::ladder(const collision::CollisionWorld& w) {
  auto& l = ladders_[&w];
  if (!l) l = std::make_unique<RelaxationLadder>(w, params_.relaxation);
  return *l;
}

std::optional<VertexId> RoadmapGrower::existing(const Graph& graph, const Configuration& q) const {
  for (VertexId v : graph.near(q, 1e-9 * scene::lengthScale(world_.metric().L()))) return v;
  return std::nullopt;
}

VertexId RoadmapGrower::addConnected(Graph& graph, const Configuration& q, int& edges_added) const {
  if (auto v = existing(graph, q)) return *v;
  std::vector<VertexId> near = graph.near(q, *params_.radius);
  if (int(near.size()) > params_.max_near) near.resize(params_.max_near);
  const VertexId v = graph.addVertex(q);
  for (VertexId n : near)
    if (world_.isMotionValid(q, graph.vertex(n))) {
      graph.addEdge(v, n);
      ++edges_added;
    }
  return v;
}

bool RoadmapGrower::usefulCycle(const Graph& graph, const Configuration& q) const {
  std::vector<VertexId> near = graph.near(q, *params_.radius);
  if (int(near.size()) > params_.max_near) near.resize(params_.max_near);
  const auto comp = graph.components();
  // The two nearest vertices q sees that share a component.
  std::vector<VertexId> seen;
  VertexId v1 = -1, v2 = -1;
  for (VertexId n : near) {
    if (!world_.isMotionValid(q, graph.vertex(n))) continue;
    for (VertexId s : seen)
      if (comp[s] == comp[n]) {
        v1 = s;
        v2 = n;
        break;
      }
    if (v1 >= 0) break;
    seen.push_back(n);
  }
  if (v1 < 0) return false;
  const Metric& m = graph.metric();
  const double via = m(graph.vertex(v1), q) + m(q, graph.vertex(v2));
  const double bound = params_.cycle_factor * via;
  const SearchGraph sg{graph, {}, {}};
  const auto r = astar(
      sg, v1, v2, [](int, VertexId, VertexId, double len) { return len; }, [](VertexId) { return true; }, bound);
  return !r.found;  // no roadmap path within K times the detour through q
}

double RoadmapGrower::roadmapDistance(const Graph& graph, const Configuration& a, const Configuration& b,
                                      const collision::CollisionWorld* problem_world) const {
  const collision::CollisionWorld& w = problem_world ? *problem_world : world_;
  // a and b join the roadmap (as extra search vertices) through the near vertices
  // they see; the shortest path between them is then an ordinary A* query.
  SearchGraph sg{graph, {a, b}, {}};
  const VertexId A = graph.vertexCount(), B = A + 1;
  for (const auto& [self, X] : {std::pair{A, a}, std::pair{B, b}}) {
    if (auto v = existing(graph, X)) {
      sg.extra_edges.push_back({self, *v, 0.0});
      continue;
    }
    std::vector<VertexId> near = graph.near(X, *params_.radius);
    if (int(near.size()) > params_.max_near) near.resize(params_.max_near);
    for (VertexId n : near)
      if (w.isMotionValid(X, graph.vertex(n))) sg.extra_edges.push_back({self, n, graph.metric()(X, graph.vertex(n))});
  }
  if (!problem_world) {
    const auto r = astar(
        sg, A, B, [](int, VertexId, VertexId, double len) { return len; }, [](VertexId) { return true; });
    return r.found ? r.cost : std::numeric_limits<double>::infinity();
  }
  // In a problem's world a roadmap vertex or edge may be blocked by its obstacles:
  // checked as the search reaches it, once each.
  std::map<int, bool> edge_ok;
  std::map<VertexId, bool> vertex_ok;
  const auto r = astar(
      sg, A, B,
      [&](int e, VertexId from, VertexId to, double len) {
        if (e < 0) return len;  // the query's own edges, checked above
        auto [it, fresh] = edge_ok.try_emplace(e, false);
        if (fresh) it->second = w.isMotionValid(sg.position(from), sg.position(to));
        return it->second ? len : std::numeric_limits<double>::infinity();
      },
      [&](VertexId v) {
        if (v >= graph.vertexCount()) return true;
        auto [it, fresh] = vertex_ok.try_emplace(v, false);
        if (fresh) it->second = w.isValid(graph.vertex(v));
        return it->second;
      });
  return r.found ? r.cost : std::numeric_limits<double>::infinity();
}

bool RoadmapGrower::joins(const Graph& graph, const Configuration& a, const Configuration& b,
                          const collision::CollisionWorld* problem_world) const {
  return roadmapDistance(graph, a, b, problem_world) < std::numeric_limits<double>::infinity();
}

void RoadmapGrower::addSparse(Graph& graph, VertexId a, VertexId b, const std::vector<Configuration>& path,
                              GrowResult& r, const collision::CollisionWorld& w) const {
  VertexId anchor = a;
  std::size_t i = 0;
  while (true) {
    // Farthest state reachable from the anchor in a straight line, scanning forward.
    std::size_t j = i + 1;
    while (j + 1 < path.size() && w.isMotionValid(graph.vertex(anchor), path[j + 1])) ++j;
    if (j + 1 >= path.size() && w.isMotionValid(graph.vertex(anchor), graph.vertex(b))) {
      if (anchor != b) {
        graph.addEdge(anchor, b);
        ++r.edges_added;
      }
      return;
    }
    // path[j] is reachable (the planner's own segments are valid), path[j+1] is not.
    const VertexId v = graph.addVertex(path[j]);
    ++r.vertices_added;
    graph.addEdge(anchor, v);
    ++r.edges_added;
    // Join the new vertex to roadmap vertices of other components it sees: that is
    // where a sparse roadmap gains connectivity (visibility rule).
    const auto comp = graph.components();
    std::vector<VertexId> near = graph.near(path[j], *params_.radius);
    if (int(near.size()) > params_.max_near) near.resize(params_.max_near);
    for (VertexId n : near)
      if (n != v && comp[n] != comp[v] && w.isMotionValid(path[j], graph.vertex(n))) {
        graph.addEdge(v, n);
        ++r.edges_added;
      }
    anchor = v;
    i = j;
  }
}

GrowResult RoadmapGrower::grow(Graph& graph, const Configuration& qs, const Configuration& qg,
                               const std::atomic<bool>* cancel, const collision::CollisionWorld* problem_world,
                               double time_s) {
  const collision::CollisionWorld& pw = problem_world ? *problem_world : world_;
  const auto t0 = std::chrono::steady_clock::now();
  GrowResult r;
  auto finish = [&](const char* how) {
    r.how = how;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  if (!pw.isValid(qs) || !pw.isValid(qg)) return finish("invalid endpoint");

  // Step 1-2: near sets, their components, the visibility and useful-cycle rules.
  auto limitedNear = [&](const Configuration& q) {
    auto n = graph.near(q, *params_.radius);
    if (int(n.size()) > params_.max_near) n.resize(params_.max_near);
    return n;
  };
  const auto comp = graph.components();
  std::set<int> cCs;
  for (VertexId v : limitedNear(qs)) cCs.insert(comp[v]);
  for (VertexId v : limitedNear(qg)) cCs.insert(comp[v]);
  const bool add = cCs.size() != 1 || usefulCycle(graph, qs) || usefulCycle(graph, qg);

  std::optional<VertexId> vs = existing(graph, qs), vg = existing(graph, qg);
  const int v0 = graph.vertexCount();
  if (add) {
    r.endpoints_added = true;
    vs = addConnected(graph, qs, r.edges_added);
    vg = addConnected(graph, qg, r.edges_added);
  }

  // Step 3, RunPlanner. Already joined: the roadmap answers the query -- unless
  // its answer is a detour. The useful-cycle rule of ref. [9] applied to the query
  // itself: when the roadmap's path q_start -> q_goal is longer than K times the
  // straight motion and that motion is valid, the edge is worth adding (so an
  // operator's alternative route survives next to the first one).
  const double detour = roadmapDistance(graph, qs, qg, problem_world);
  if (detour < std::numeric_limits<double>::infinity()) {
    r.connected = true;
    if (detour <= params_.cycle_factor * graph.metric()(qs, qg) || !pw.isMotionValid(qs, qg)) {
      r.vertices_added = graph.vertexCount() - v0;
      return finish("already connected");
    }
    if (!vs) vs = addConnected(graph, qs, r.edges_added);
    if (!vg) vg = addConnected(graph, qg, r.edges_added);
    if (!graph.findEdge(*vs, *vg)) {
      graph.addEdge(*vs, *vg);
      ++r.edges_added;
    }
    r.vertices_added = graph.vertexCount() - v0;
    return finish("useful cycle");
  }
  if (!vs) vs = addConnected(graph, qs, r.edges_added);
  if (!vg) vg = addConnected(graph, qg, r.edges_added);
  r.vertices_added = graph.vertexCount() - v0;
  if (pw.isMotionValid(qs, qg)) {
    graph.addEdge(*vs, *vg);
    ++r.edges_added;
    r.connected = true;
    return finish("straight edge");
  }
  const double guard = time_s > 0 ? std::min(time_s, params_.planner_time_s) : params_.planner_time_s;
  std::vector<Configuration> path;
  if (params_.narrow_passage == NarrowPassage::kRelaxation) {
    const RelaxationRun run = ladder(pw).plan(qs, qg, guard, cancel, params_.relaxation_progress);
    ++runs_;
    r.relaxation = run.status;
    r.repairs = run.repairs;
    r.relaxation_level = run.level;
    if (!run.solved()) return finish("relaxation failed");
    path = run.path;
  } else {
    const OmplRun run = runOmplPlanner(pw, qs, qg, params_.planner, guard, params_.planner_check_budget, cancel);
    ++runs_;
    if (!run.solved) return finish("planner failed");
    path = run.path;
  }
  addSparse(graph, *vs, *vg, path, r, pw);
  r.vertices_added = graph.vertexCount() - v0;
  r.connected = true;
  return finish(params_.narrow_passage == NarrowPassage::kRelaxation ? "relaxation" : "planner");
}

}  // namespace regrip::roadmap
