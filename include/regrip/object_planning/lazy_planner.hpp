#pragma once
// Object-level planning on the roadmap: lazy PRM with vertex costs (paper
// section III-C, after Bohlin & Kavraki's Lazy PRM, ref. [21]).
//
// Start and goal join the roadmap through valid straight edges to their nearest
// vertices. A* finds the cheapest candidate path, where traversing edge e = (a, b)
// costs
//     w(e) = length(e) + cost_weight * (c(a) + c(b)) / 2 + edge_cost_weight * c(e),
// c the learned vertex and edge costs (0 at first). The candidate's vertices, then
// its edges, are checked against the current environment (the problem's obstacles
// included); what is invalid is flagged unusable and the search runs again. Flags
// live in the query only (they reset after it); costs persist.
//
// Learning (docs/learning.md). One rule for vertices and edges: an event at a
// configuration y changes the cost of every vertex x by
//     sign * c_b(x, y),   c_b(x, y) = q / (1 + (d(x, y) / r)^2),
// and of every edge by sign * c_b(m, y), m its midpoint, floored at 0. A bump
// (sign +1, radius r = bump_radius) at every invalid configuration found on a
// candidate -- an invalid vertex, or the first invalid state along an invalid edge
// ("some configuration y in a plan candidate", section III-C) -- and at the
// grasp search's dead ends (III-D); an unbump (sign -1, radius unbump_radius) at
// every vertex of the valid candidate (III-C) and at evenly spaced points of a
// completed plan (III-D).
//
// Why edge costs (our extension): on a sparse roadmap two routes can share both
// end vertices -- on the ring-and-card roadmap the straight slide 1 -> 4 and the
// way round through 30..33 -- and then no vertex cost can tell them apart; only the
// edge can learn which one meets the obstacle. Why a smaller unbump radius (our
// deviation from "the opposite of the cost bump"): a valid configuration proves
// little about its neighbours in a narrow passage, and on a sparse roadmap the
// valid detour passes through the very vertex next to the blocked spot (0.016
// away on that roadmap); unbumping as widely as we bump wiped every learned cost
// within a run or two, so the planner went back into the obstacle.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "regrip/collision/world.hpp"
#include "regrip/core/path.hpp"
#include "regrip/roadmap/graph.hpp"
#include "regrip/roadmap/learned_costs.hpp"

namespace regrip::object_planning {

/// Validity of states and motions, as the planner sees it (a mock in tests).
class ValidityOracle {
 public:
  virtual ~ValidityOracle() = default;
  virtual bool stateValid(const Configuration& X) const = 0;
  virtual bool motionValid(const Configuration& a, const Configuration& b) const = 0;
  /// For an invalid motion: the fraction t of a -> b where it first becomes
  /// invalid (where the cost bump goes). The default guesses the middle.
  virtual double firstInvalidFraction(const Configuration&, const Configuration&) const { return 0.5; }
};

/// The oracle of a collision world, at the world's resolution.
class WorldOracle : public ValidityOracle {
 public:
  explicit WorldOracle(const collision::CollisionWorld& world) : world_(world) {}
  bool stateValid(const Configuration& X) const override { return world_.isValid(X); }
  bool motionValid(const Configuration& a, const Configuration& b) const override { return world_.isMotionValid(a, b); }
  double firstInvalidFraction(const Configuration& a, const Configuration& b) const override;

 private:
  const collision::CollisionWorld& world_;
};

// Lengths: connect_radius, bump_height and the radii are in metric units (m) when
// set; left unset they are multiples of the scene's metric length L, the values
// below for the ring-and-card puzzle (L = 0.05) times L / 0.05 (resolved(L);
// docs/learning.md, "Units"), so a scene written in other units plans the same.
struct LazyPlannerParams {
  int connect_k = 10;      ///< nearest vertices tried when joining start / goal
  int connect_enough = 3;  ///< ... stopping after this many valid edges
  /// ... within this distance [metric units]; unset: 3 L (0.15 on the ring-and-card puzzle).
  std::optional<double> connect_radius;
  double cost_weight = 1.0;       ///< weight of vertex costs against lengths
  double edge_cost_weight = 1.0;  ///< weight of edge costs against lengths
  /// q of the cost bump and unbump [metric units of path length]; unset: 20 L (1.0
  /// on the ring-and-card puzzle): about the detour a blocked route costs (there the
  /// way round is 0.45 longer than the straight slide), so that one run into an
  /// obstacle outweighs it and the detour is kept after the obstacle is gone (paper
  /// Table II).
  std::optional<double> bump_height;
  /// r of the cost bump [metric units]; unset: 0.6 L (0.03): about a third of the
  /// roadmap's typical edge (0.06-0.1 on the ring-and-card roadmap), so that an
  /// invalid state reaches the vertices of its own edge strongly (c_b = q / 2 at
  /// d = r) and the next vertex but one hardly at all (c_b < q / 10 at d > 3 r).
  std::optional<double> bump_radius;
  /// r of the unbump [metric units]; unset: 0.2 L (0.01), a third of the bump's,
  /// about 3 collision-check steps: a valid configuration clears its own vertex (and
  /// edges through it halfway at most, c_b(m) < q / 25 at an edge midpoint 0.05
  /// away) and hardly the blocked spot beside it (see above).
  std::optional<double> unbump_radius;
  int max_candidates = 500;       ///< candidate paths before giving up
  bool unbump_on_success = true;  ///< lower costs around a valid candidate's vertices

  /// @throws InputError naming the field for an invalid value.
  void validate() const;
  /// A copy with every unset length filled in for metric length `metric_length`
  /// (the planner uses its graph's L).
  LazyPlannerParams resolved(double metric_length) const;
};

enum class ObjectPlanStatus { kSolved, kStartNotConnected, kGoalNotConnected, kNoPath, kCandidateLimit };
const char* toString(ObjectPlanStatus s);

struct ObjectPlanStats {
  int candidates = 0;
  int vertices_checked = 0, edges_checked = 0;
  int invalid_vertices = 0, invalid_edges = 0;
  int bumps = 0;
  double connect_s = 0, search_s = 0, validate_s = 0;
};

struct ObjectPlan {
  ObjectPlanStatus status = ObjectPlanStatus::kNoPath;
  std::vector<Configuration> path;          ///< start, roadmap vertices..., goal
  std::vector<roadmap::VertexId> vertices;  ///< roadmap vertices of the path
  double length = 0;                        ///< metric length of the path
  ObjectPlanStats stats;
  bool solved() const { return status == ObjectPlanStatus::kSolved; }
};

class LazyPlanner {
 public:
  explicit LazyPlanner(LazyPlannerParams params = {});

  /// Plans start -> goal on `graph`, checking everything with `oracle`. Bumps and
  /// unbumps `costs` (persist them yourself for learning: RoadmapStore::saveCosts).
  /// @throws std::logic_error when `costs` does not fit `graph` (LearnedCosts::fits).
  ObjectPlan plan(const roadmap::Graph& graph, roadmap::LearnedCosts& costs, const ValidityOracle& oracle,
                  const Configuration& start, const Configuration& goal) const {
    return plan(graph, costs, oracle, oracle, start, goal);
  }
  /// The same, with roadmap vertices and edges checked by `roadmap_oracle` and the
  /// query's own edges (start and goal joined to the roadmap) by `query_oracle`.
  /// A roadmap grown against the scene's fixed objects (the store's scene hash
  /// guarantees which) needs only the problem's extra obstacles checked:
  /// Scene::obstacleWorld.
  ObjectPlan plan(const roadmap::Graph& graph, roadmap::LearnedCosts& costs, const ValidityOracle& roadmap_oracle,
                  const ValidityOracle& query_oracle, const Configuration& start, const Configuration& goal) const;

  /// The cost bump around a configuration y (paper sections III-C, III-D):
  /// adds sign * c_b(x, y) = sign * q / (1 + (d(x, y) / r)^2) to the cost of every
  /// vertex x of `graph`, and sign * c_b(m, y) to every edge, m its midpoint; a
  /// cost never goes below 0. q = bump_height; r = bump_radius for a bump (sign >
  /// 0), unbump_radius for an unbump (sign < 0), resolved for the graph's L; |sign| scales q. sign = +1 bumps
  /// (an invalid configuration on a candidate; a dead end of the grasp sequence
  /// search), sign = -1 unbumps (a valid candidate; a successful plan). Counts one
  /// event of `source` in costs.events. Cost: one metric evaluation per vertex and
  /// per edge.
  /// @throws std::logic_error when `costs` does not fit `graph`.
  void bump(const roadmap::Graph& graph, roadmap::LearnedCosts& costs, const Configuration& y, double sign = +1.0,
            roadmap::CostSource source = roadmap::CostSource::kUntracked) const;

  const LazyPlannerParams& params() const { return params_; }

 private:
  LazyPlannerParams params_;
};

}  // namespace regrip::object_planning

namespace regrip::object_planning {

/// Shortens a valid path with OMPL's PathSimplifier (random shortcuts, as MoveIt's
/// simplification does), then re-validates every segment in `world` at its
/// resolution; returns the input unchanged if the result does not validate.
/// Random choices come from OMPL's generator (seeded by roadmap::seedOmpl).
std::vector<Configuration> shortcutPath(const collision::CollisionWorld& world, const std::vector<Configuration>& path);

}  // namespace regrip::object_planning
