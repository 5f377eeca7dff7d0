#include "regrip/object_planning/lazy_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "regrip/core/error.hpp"
#include "regrip/core/interpolation.hpp"
#include "regrip/roadmap/search.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::object_planning {

using roadmap::VertexId;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

enum Flag : char { kUnknown = 0, kValid = 1, kInvalid = 2 };

}  // namespace

void LazyPlannerParams::validate() const {
  auto pos = [](double v, const char* f) {
    if (!(v > 0) || !std::isfinite(v)) throw InputError("", f, "must be a positive number");
  };
  if (connect_k < 1) throw InputError("", "connect_k", "must be at least 1");
  if (connect_enough < 1) throw InputError("", "connect_enough", "must be at least 1");
  if (connect_radius) pos(*connect_radius, "connect_radius");
  if (bump_radius) pos(*bump_radius, "bump_radius");
  if (unbump_radius) pos(*unbump_radius, "unbump_radius");
  if (!(cost_weight >= 0) || !std::isfinite(cost_weight)) throw InputError("", "cost_weight", "must be >= 0");
  if (!(edge_cost_weight >= 0) || !std::isfinite(edge_cost_weight))
    throw InputError("", "edge_cost_weight", "must be >= 0");
  if (bump_height && (!(*bump_height >= 0) || !std::isfinite(*bump_height)))
    throw InputError("", "bump_height", "must be >= 0");
  if (max_candidates < 1) throw InputError("", "max_candidates", "must be at least 1");
}

const char* toString(ObjectPlanStatus s) {
  switch (s) {
    case ObjectPlanStatus::kSolved:
      return "solved";
    case ObjectPlanStatus::kStartNotConnected:
      return "start_not_connected";
    case ObjectPlanStatus::kGoalNotConnected:
      return "goal_not_connected";
    case ObjectPlanStatus::kNoPath:
      return "no_path";
    case ObjectPlanStatus::kCandidateLimit:
      return "candidate_limit";
  }
  return "unknown";
}

double WorldOracle::firstInvalidFraction(const Configuration& a, const Configuration& b) const {
  // validFraction ends the motion certified free; the first step not certified ends one step on.
  const double t = world_.validFraction(a, b);
  const int n = stepsFor(world_.metric(), a, b, world_.resolution());
  return std::min(1.0, t + 1.0 / n);
}

LazyPlannerParams LazyPlannerParams::resolved(double metric_length) const {
  // The values tuned on the ring-and-card puzzle (L = 0.05) times L / 0.05: exactly
  // them there (scene/scene.hpp, kReferenceMetricLength).
  const double s = scene::lengthScale(metric_length);
  LazyPlannerParams p = *this;
  if (!p.connect_radius) p.connect_radius = 0.15 * s;  // 3 L
  if (!p.bump_height) p.bump_height = 1.0 * s;         // 20 L
  if (!p.bump_radius) p.bump_radius = 0.03 * s;        // 0.6 L
  if (!p.unbump_radius) p.unbump_radius = 0.01 * s;    // 0.2 L
  return p;
}

LazyPlanner::LazyPlanner(LazyPlannerParams params) : params_(params) { params_.validate(); }

void LazyPlanner::bump(const roadmap::Graph& graph, roadmap::LearnedCosts& costs, const Configuration& y, double sign,
                       roadmap::CostSource source) const {
  REGRIP_CHECK(costs.fits(graph), "learned costs must have one entry per vertex and edge of the graph");
  // The paper applies the bump to every vertex (its roadmap is small); so do we,
  // and to every edge: a few thousand metric evaluations cost microseconds. One
  // rule for both (lazy_planner.hpp): an unbump lowers every edge near y too, not
  // only the path's own, so an edge nobody uses again can still recover.
  const LazyPlannerParams p = params_.resolved(graph.metric().L());
  const double r = sign > 0 ? *p.bump_radius : *p.unbump_radius;
  auto apply = [&](double& c, const Configuration& x) {
    const double d = graph.metric()(x, y) / r;
    c = std::max(0.0, c + sign * *p.bump_height / (1.0 + d * d));
  };
  for (VertexId x = 0; x < graph.vertexCount(); ++x) apply(costs.vertex[x], graph.vertex(x));
  for (roadmap::EdgeId e = 0; e < graph.edgeCount(); ++e) {
    const auto& E = graph.edge(e);
    apply(costs.edge[e], interpolate(graph.vertex(E.a), graph.vertex(E.b), 0.5));
  }
  costs.events.count(source);
}

namespace {

/// One query's working state: the roadmap plus the query's start S and goal G as
/// extra search vertices, and the per-query validity flags (paper: "after the
/// planner terminates, all validity flags are reset" -- they die with the query).
struct Query {
  Query(const roadmap::Graph& g, const Configuration& start, const Configuration& goal)
      : graph(g),
        sg{g, {start, goal}, {}},
        S(g.vertexCount()),
        G(g.vertexCount() + 1),
        vflag(g.vertexCount() + 2, kUnknown),
        eflag(g.edgeCount(), kUnknown) {
    vflag[S] = vflag[G] = kValid;
  }
  bool touches(VertexId v) const {
    return std::any_of(sg.extra_edges.begin(), sg.extra_edges.end(),
                       [v](const auto& e) { return e.a == v || e.b == v; });
  }
  const roadmap::Graph& graph;
  roadmap::SearchGraph sg;
  const VertexId S, G;
  std::vector<char> vflag, eflag;
};

/// Joins start and goal to their nearest vertices by straight edges checked now,
/// against the full environment (they are new; a failure here is the fixed
/// object's doing, so it teaches no costs). Nearest first; an endpoint that is a
/// roadmap vertex uses it; joining stops after `connect_enough` valid edges.
void joinEndpoints(Query& q, const LazyPlannerParams& p, const ValidityOracle& oracle, ObjectPlanStats& stats) {
  const Metric& m = q.graph.metric();
  const double same = 1e-12 * scene::lengthScale(m.L());  // an endpoint that is a vertex, up to rounding
  auto join = [&](VertexId self, const Configuration& X) {
    int joined = 0;
    for (VertexId v : q.graph.nearestK(X, p.connect_k)) {
      const double d = m(X, q.graph.vertex(v));
      if (d > *p.connect_radius || joined >= p.connect_enough) break;
      ++stats.edges_checked;
      if (d < same ? oracle.stateValid(X) : oracle.motionValid(X, q.graph.vertex(v))) {
        q.sg.extra_edges.push_back({self, v, d});
        ++joined;
        if (d < same) break;
      }
    }
  };
  const Configuration &start = q.sg.extra_vertices[0], &goal = q.sg.extra_vertices[1];
  join(q.S, start);
  join(q.G, goal);
  if (m(start, goal) <= *p.connect_radius) {
    ++stats.edges_checked;
    if (oracle.motionValid(start, goal)) q.sg.extra_edges.push_back({q.S, q.G, m(start, goal)});
  }
}

/// Checks a candidate's unknown vertices, then (all of them valid) its unknown
/// edges up to the first invalid one, flagging what it checked and bumping the
/// costs around every invalid configuration found. True when all is valid.
bool validateCandidate(Query& q, const roadmap::SearchResult& cand, const LazyPlanner& planner,
                       roadmap::LearnedCosts& costs, const ValidityOracle& oracle, ObjectPlanStats& stats) {
  const roadmap::Graph& graph = q.graph;
  bool ok = true;
  // Vertices first: a state check is far cheaper than a motion check.
  for (VertexId v : cand.vertices) {
    if (q.vflag[v] != kUnknown) continue;
    ++stats.vertices_checked;
    if (oracle.stateValid(graph.vertex(v))) {
      q.vflag[v] = kValid;
    } else {
      q.vflag[v] = kInvalid;
      ++stats.invalid_vertices;
      ++stats.bumps;
      planner.bump(graph, costs, graph.vertex(v), +1.0, roadmap::CostSource::kLazyInvalid);
      ok = false;
    }
  }
  if (!ok) return false;
  for (const int e : cand.edges) {
    if (e < 0 || q.eflag[e] != kUnknown) continue;  // the query's edges were checked when made
    ++stats.edges_checked;
    const Configuration& A = graph.vertex(graph.edge(e).a);
    const Configuration& B = graph.vertex(graph.edge(e).b);
    if (oracle.motionValid(A, B)) {
      q.eflag[e] = kValid;
      continue;
    }
    q.eflag[e] = kInvalid;
    ++stats.invalid_edges;
    ++stats.bumps;
    // "Some configuration y in a plan candidate" (III-C): the first invalid one.
    planner.bump(graph, costs, interpolate(A, B, oracle.firstInvalidFraction(A, B)), +1.0,
                 roadmap::CostSource::kLazyInvalid);
    return false;  // re-plan at once: the rest of this candidate may never be needed
  }
  return true;
}

}  // namespace

ObjectPlan LazyPlanner::plan(const roadmap::Graph& graph, roadmap::LearnedCosts& costs, const ValidityOracle& oracle,
                             const ValidityOracle& query_oracle, const Configuration& start,
                             const Configuration& goal) const {
  REGRIP_CHECK(costs.fits(graph), "learned costs must have one entry per vertex and edge of the graph");
  ObjectPlan out;
  Query q(graph, start, goal);
  auto t = Clock::now();
  joinEndpoints(q, params_.resolved(graph.metric().L()), query_oracle, out.stats);
  out.stats.connect_s = since(t);
  if (!q.touches(q.S)) {
    out.status = ObjectPlanStatus::kStartNotConnected;
    return out;
  }
  if (!q.touches(q.G)) {
    out.status = ObjectPlanStatus::kGoalNotConnected;
    return out;
  }

  // w(e) = length + cost_weight * (c(a) + c(b)) / 2 + edge_cost_weight * c(e); the
  // query's own vertices and edges cost nothing. Read at every relaxation, so a
  // bump between candidates steers the next search.
  const int n = graph.vertexCount();
  const double wv = params_.cost_weight, we = params_.edge_cost_weight;
  auto cost = [&](VertexId v) { return v < n ? costs.vertex[v] : 0.0; };
  const roadmap::WeightFn weight = [&](int e, VertexId a, VertexId b, double len) {
    if (e >= 0 && q.eflag[e] == kInvalid) return std::numeric_limits<double>::infinity();
    return len + wv * 0.5 * (cost(a) + cost(b)) + (e >= 0 ? we * costs.edge[e] : 0.0);
  };
  const roadmap::VertexOkFn vertexOk = [&](VertexId v) { return q.vflag[v] != kInvalid; };

  for (int c = 0; c < params_.max_candidates; ++c) {
    t = Clock::now();
    const auto cand = roadmap::astar(q.sg, q.S, q.G, weight, vertexOk);
    out.stats.search_s += since(t);
    if (!cand.found) {
      out.status = ObjectPlanStatus::kNoPath;
      return out;
    }
    ++out.stats.candidates;
    t = Clock::now();
    const bool ok = validateCandidate(q, cand, *this, costs, oracle, out.stats);
    out.stats.validate_s += since(t);
    if (!ok) continue;

    out.status = ObjectPlanStatus::kSolved;
    for (VertexId v : cand.vertices) {
      out.path.push_back(q.sg.position(v));
      if (v < n) out.vertices.push_back(v);
    }
    out.length = pathLength(graph.metric(), out.path);
    if (params_.unbump_on_success)  // around every vertex of the valid candidate (III-C)
      for (VertexId v : out.vertices) bump(graph, costs, graph.vertex(v), -1.0, roadmap::CostSource::kLazyValid);
    return out;
  }
  out.status = ObjectPlanStatus::kCandidateLimit;
  return out;
}

}  // namespace regrip::object_planning
