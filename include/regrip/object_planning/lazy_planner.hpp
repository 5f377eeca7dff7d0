#pragma once
// Object-level planning on the roadmap: lazy PRM with vertex costs (paper
// section III-C, after Bohlin & Kavraki's Lazy PRM, ref. [21]).
//
// Start and goal join the roadmap through valid straight edges to their nearest
// vertices. A* finds the cheapest candidate path, where traversing edge (a, b)
// costs
//     w(a, b) = length(a, b) + cost_weight * (c(a) + c(b)) / 2,
// c the learned vertex costs (0 at first). The candidate's vertices, then its
// edges, are checked against the current environment (the problem's obstacles
// included); what is invalid is flagged unusable and the search runs again.
// Flags live in the query only (they reset after it); costs persist.
//
// Learning: every invalid configuration y found on a candidate -- an invalid
// vertex, or the first invalid state along an invalid edge ("some configuration y
// in a plan candidate", section III-C) -- bumps every vertex x by
//     c_b(x, y) = q / (1 + (d(x, y) / r)^2),
// and every edge by c_b(m, y), m its midpoint. Edge costs are our extension of the
// paper's vertex costs: on a sparse roadmap two routes can share both end vertices
// (a straight slide from hole to hole, and the way round), and bumping vertices then
// raises both alike -- only the edge can learn which one meets the obstacle. A valid
// candidate unbumps (the same formula subtracted, floored at 0) around each of its
// vertices: every vertex, as in the paper, but only the candidate's own edges -- a
// valid path proves its edges free, not the blocked edge that shares its ends.
#include <cstdint>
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

struct LazyPlannerParams {
  int connect_k = 10;            ///< nearest vertices tried when joining start / goal
  int connect_enough = 3;        ///< ... stopping after this many valid edges
  double connect_radius = 0.15;  ///< ... within this distance [metric units]
  double cost_weight = 1.0;      ///< weight of vertex costs against lengths
  /// q of the cost bump [metric units of path length]: about a short path's length
  /// (the ring-and-card paths are 0.25-1.0), so that two or three runs into an
  /// obstacle outweigh a detour of that size (paper Table II).
  double bump_height = 0.25;
  double bump_radius = 0.03;      ///< r of the cost bump [metric units]
  int max_candidates = 500;       ///< candidate paths before giving up
  bool unbump_on_success = true;  ///< lower costs around a valid candidate's vertices

  /// @throws InputError naming the field for an invalid value.
  void validate() const;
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

  /// The cost bump around a configuration y (paper section III-C):
  /// c_b(x, y) = q / (1 + (d(x, y) / r)^2), q = bump_height, r = bump_radius,
  /// added times `sign` to the cost of every vertex x of `graph` and, at the edge's
  /// midpoint m, c_b(m, y) to every edge -- or only to the edges in `edges` when
  /// given. sign = +1 bumps (an invalid configuration on a candidate here; a dead
  /// end of the grasp sequence search, paper III-D), sign = -1 unbumps (a valid
  /// candidate, a successful plan); a cost never goes below 0. Cost: one metric
  /// evaluation per vertex and edge touched.
  /// @throws std::logic_error when `costs` does not fit `graph`.
  void bump(const roadmap::Graph& graph, roadmap::LearnedCosts& costs, const Configuration& y, double sign = +1.0,
            const std::vector<roadmap::EdgeId>* edges = nullptr) const;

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
