#include "regrip/object_planning/lazy_planner.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <limits>

#include "regrip/core/error.hpp"
#include "regrip/core/interpolation.hpp"
#include "regrip/roadmap/search.hpp"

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
  pos(connect_radius, "connect_radius");
  pos(bump_radius, "bump_radius");
  if (!(cost_weight >= 0) || !std::isfinite(cost_weight)) throw InputError("", "cost_weight", "must be >= 0");
  if (!(bump_height >= 0) || !std::isfinite(bump_height)) throw InputError("", "bump_height", "must be >= 0");
  if (max_candidates < 1) throw InputError("", "max_candidates", "must be at least 1");
}

const char* toString(ObjectPlanStatus s) {
  switch (s) {
    case ObjectPlanStatus::kSolved: return "solved";
    case ObjectPlanStatus::kStartNotConnected: return "start_not_connected";
    case ObjectPlanStatus::kGoalNotConnected: return "goal_not_connected";
    case ObjectPlanStatus::kNoPath: return "no_path";
    case ObjectPlanStatus::kCandidateLimit: return "candidate_limit";
  }
  return "unknown";
}

double WorldOracle::firstInvalidFraction(const Configuration& a, const Configuration& b) const {
  // validFraction is the last valid fraction; the invalid state is one step on.
  const double t = world_.validFraction(a, b);
  const int n = stepsFor(world_.metric(), a, b, world_.resolution());
  return std::min(1.0, t + 1.0 / n);
}

double pathLength(const Metric& metric, const std::vector<Configuration>& path) {
  double L = 0;
  for (std::size_t i = 1; i < path.size(); ++i) L += metric(path[i - 1], path[i]);
  return L;
}

LazyPlanner::LazyPlanner(LazyPlannerParams params) : params_(params) { params_.validate(); }

void LazyPlanner::bump(roadmap::Graph& graph, const Configuration& y, double sign,
                       const std::vector<roadmap::EdgeId>* edges) const {
  // The paper applies the bump to every vertex (its roadmap is small); so do we:
  // a few thousand metric evaluations cost microseconds.
  const double r = params_.bump_radius;
  for (VertexId x = 0; x < graph.vertexCount(); ++x) {
    const double d = graph.metric()(graph.vertex(x), y) / r;
    const double c = graph.cost(x) + sign * params_.bump_height / (1.0 + d * d);
    graph.setCost(x, std::max(0.0, c));
  }
  auto bumpEdge = [&](roadmap::EdgeId e) {
    const auto& E = graph.edge(e);
    const double d = graph.metric()(interpolate(graph.vertex(E.a), graph.vertex(E.b), 0.5), y) / r;
    graph.setEdgeCost(e, std::max(0.0, E.cost + sign * params_.bump_height / (1.0 + d * d)));
  };
  if (edges)
    for (roadmap::EdgeId e : *edges) bumpEdge(e);
  else
    for (roadmap::EdgeId e = 0; e < graph.edgeCount(); ++e) bumpEdge(e);
}

ObjectPlan LazyPlanner::plan(roadmap::Graph& graph, const ValidityOracle& oracle, const ValidityOracle& query_oracle,
                             const Configuration& start, const Configuration& goal) const {
  ObjectPlan out;
  const Metric& m = graph.metric();
  const int n = graph.vertexCount();
  const VertexId S = n, G = n + 1;  // the query's own vertices
  auto t = Clock::now();

  // Join start and goal to their nearest vertices by straight edges checked now,
  // against the full environment (they are new; a failure here is the fixed
  // object's doing, so it teaches no costs). Nearest first; an endpoint that is a
  // roadmap vertex uses it; joining stops after `connect_enough` valid edges.
  roadmap::SearchGraph sg{graph, {start, goal}, {}};
  auto join = [&](VertexId self, const Configuration& X) {
    int joined = 0;
    for (VertexId v : graph.nearestK(X, params_.connect_k)) {
      const double d = m(X, graph.vertex(v));
      if (d > params_.connect_radius || joined >= params_.connect_enough) break;
      ++out.stats.edges_checked;
      if (d < 1e-12 ? query_oracle.stateValid(X) : query_oracle.motionValid(X, graph.vertex(v))) {
        sg.extra_edges.push_back({self, v, d});
        ++joined;
        if (d < 1e-12) break;
      }
    }
  };
  join(S, start);
  join(G, goal);
  if (m(start, goal) <= params_.connect_radius) {
    ++out.stats.edges_checked;
    if (query_oracle.motionValid(start, goal)) sg.extra_edges.push_back({S, G, m(start, goal)});
  }
  out.stats.connect_s = since(t);
  auto touches = [&](VertexId v) {
    return std::any_of(sg.extra_edges.begin(), sg.extra_edges.end(), [v](const auto& e) { return e.a == v || e.b == v; });
  };
  if (!touches(S)) {
    out.status = ObjectPlanStatus::kStartNotConnected;
    return out;
  }
  if (!touches(G)) {
    out.status = ObjectPlanStatus::kGoalNotConnected;
    return out;
  }

  // Per-query validity flags (paper: "after the planner terminates, all validity
  // flags are reset" -- they simply die with the query).
  std::vector<char> vflag(n + 2, kUnknown), eflag(graph.edgeCount(), kUnknown);
  vflag[S] = vflag[G] = kValid;
  const double w = params_.cost_weight;
  auto cost = [&](VertexId v) { return v < n ? graph.cost(v) : 0.0; };
  const roadmap::WeightFn weight = [&](int e, VertexId a, VertexId b, double len) {
    if (e >= 0 && eflag[e] == kInvalid) return std::numeric_limits<double>::infinity();
    return len + w * (0.5 * (cost(a) + cost(b)) + (e >= 0 ? graph.edge(e).cost : 0.0));
  };
  const roadmap::VertexOkFn vertexOk = [&](VertexId v) { return vflag[v] != kInvalid; };

  for (int c = 0; c < params_.max_candidates; ++c) {
    t = Clock::now();
    const auto cand = roadmap::astar(sg, S, G, weight, vertexOk);
    out.stats.search_s += since(t);
    if (!cand.found) {
      out.status = ObjectPlanStatus::kNoPath;
      return out;
    }
    ++out.stats.candidates;
    t = Clock::now();
    bool ok = true;
    // Vertices first: a state check is far cheaper than a motion check.
    for (VertexId v : cand.vertices) {
      if (vflag[v] != kUnknown) continue;
      ++out.stats.vertices_checked;
      if (oracle.stateValid(graph.vertex(v))) {
        vflag[v] = kValid;
      } else {
        vflag[v] = kInvalid;
        ++out.stats.invalid_vertices;
        ++out.stats.bumps;
        bump(graph, graph.vertex(v), +1.0);
        ok = false;
      }
    }
    if (ok)
      for (std::size_t k = 0; k < cand.edges.size(); ++k) {
        const int e = cand.edges[k];
        if (e < 0 || eflag[e] != kUnknown) continue;  // the query's edges were checked when made
        ++out.stats.edges_checked;
        const Configuration& A = graph.vertex(graph.edge(e).a);
        const Configuration& B = graph.vertex(graph.edge(e).b);
        if (oracle.motionValid(A, B)) {
          eflag[e] = kValid;
        } else {
          eflag[e] = kInvalid;
          ++out.stats.invalid_edges;
          ++out.stats.bumps;
          bump(graph, interpolate(A, B, oracle.firstInvalidFraction(A, B)), +1.0);
          ok = false;
          break;  // re-plan at once: the rest of this candidate may never be needed
        }
      }
    out.stats.validate_s += since(t);
    if (!ok) continue;

    out.status = ObjectPlanStatus::kSolved;
    for (VertexId v : cand.vertices) {
      out.path.push_back(sg.position(v));
      if (v < n) out.vertices.push_back(v);
    }
    out.length = pathLength(m, out.path);
    if (params_.unbump_on_success) {
      std::vector<roadmap::EdgeId> used;
      for (int e : cand.edges)
        if (e >= 0) used.push_back(e);
      for (VertexId v : out.vertices) bump(graph, graph.vertex(v), -1.0, &used);
    }
    return out;
  }
  out.status = ObjectPlanStatus::kCandidateLimit;
  return out;
}

}  // namespace regrip::object_planning
