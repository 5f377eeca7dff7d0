#pragma once
// GrowRoadmap, the paper's Algorithm 1 (section III-A): a sparse roadmap of the
// movable object grown one query (q_start, q_goal) at a time.
//
//  1. startNear, goalNear = vertices within r of q_start, q_goal.
//  2. If the near vertices span other than one connected component (none, or
//     several: the visibility rule of ref. [8]), or ULoop(q_start) or ULoop(q_goal)
//     (the useful-cycle rule of ref. [9], below), add q_start and q_goal and join
//     each to its near vertices by the straight edges that are valid.
//  3. RunPlanner connects q_start and q_goal: nothing to do when the roadmap
//     already joins them; else the straight motion if valid; else an OMPL planner
//     (RRTConnect by default) within a budget. The path it returns is added
//     sparsely: walking from q_start, a path state becomes a vertex only where a
//     straight valid edge from the last vertex added cannot reach further.
//
// ULoop(q): let v1, v2 be the two nearest vertices within r of q, in one
// component, that q sees (valid straight edges). q closes a useful cycle when the
// roadmap's shortest path v1 -> v2 is longer than K * (d(v1, q) + d(q, v2)): the
// new vertex shortens the roadmap substantially. K = 2 by default (ref. [9] uses
// 1.5 - 3). The same rule is applied to the query itself: when the roadmap
// joins q_start and q_goal only by a path longer than K * d(q_start, q_goal) and
// the straight motion is valid, q_start, q_goal and that edge are added ("useful
// cycle"). Without it an operator's second route through a narrow passage would
// be dropped as redundant -- and lost exactly when an obstacle blocks the first.
//
// Growing from a whole set of queries (keyframe chains, random queries): see
// roadmap/grow_session.hpp.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "regrip/collision/world.hpp"
#include "regrip/roadmap/graph.hpp"
#include "regrip/roadmap/relaxation.hpp"

namespace regrip::roadmap {

/// What RunPlanner does when neither the roadmap nor the straight motion joins a
/// query (docs/roadmap.md, "Growth without an operator").
enum class NarrowPassage {
  kNone,        ///< the OMPL planner alone, as in the paper (an operator's keyframes make it easy)
  kRelaxation,  ///< iterative relaxation of constraints (roadmap/relaxation.hpp) with that planner
};
const char* toString(NarrowPassage n);
/// "none" or "relaxation". @throws InputError naming `field` for another name.
NarrowPassage narrowPassageFromName(const std::string& name, const std::string& field = "narrow_passage");

struct GrowParams {
  /// r: near-set radius [metric units, m]. Unset: 1.2 L, L the scene's metric
  /// length (0.06 on the ring-and-card puzzle; scene::lengthScale).
  std::optional<double> radius;
  double cycle_factor = 2.0;  ///< K of the useful-cycle rule
  int max_near = 12;          ///< at most this many near vertices are tried per new vertex
  std::string planner = "RRTConnect";
  double planner_time_s = 10.0;  ///< wall-time guard of one RunPlanner call
  /// Collision checks one RunPlanner call may spend: a budget in checks, not in
  /// seconds, so the same seed grows the same roadmap on any machine.
  std::uint64_t planner_check_budget = 2'000'000;
  NarrowPassage narrow_passage = NarrowPassage::kNone;
  RelaxationParams relaxation;  ///< used with NarrowPassage::kRelaxation; its planner is `planner`
  /// Called as a relaxation plan reaches each level (progress lines; no effect on the result).
  RelaxationProgressFn relaxation_progress;
  // No seed here: RunPlanner draws from OMPL's process-wide generator, seeded once
  // by the caller (roadmap::seedOmpl; see roadmap/grow_session.hpp, "Seeding").

  /// @throws InputError (field named) for a non-positive or non-finite value.
  void validate() const;
  /// A copy with the lengths left unset filled in for a scene of metric length
  /// `metric_length` (what RoadmapGrower uses).
  GrowParams resolved(double metric_length) const;
};

struct GrowResult {
  bool endpoints_added = false;  ///< step 2 added q_start and q_goal
  bool connected = false;        ///< q_start and q_goal are joined in the roadmap afterwards
  std::string how;               ///< "already connected", "useful cycle", "straight edge", "planner", "planner failed",
                                 ///< "invalid endpoint"
  int vertices_added = 0, edges_added = 0;
  double seconds = 0;
  /// With NarrowPassage::kRelaxation and a planner call: how it ended, and its
  /// local repairs.
  std::optional<RelaxationStatus> relaxation;
  int repairs = 0;
  double relaxation_level = 0;  ///< RelaxationRun::level: where a failed one stopped
};

class RoadmapGrower {
 public:
  /// `world` is the fixed object alone (no problem obstacles): the roadmap serves
  /// every environment, and obstacles are handled lazily at query time.
  RoadmapGrower(const collision::CollisionWorld& world, GrowParams params);
  ~RoadmapGrower();

  /// Algorithm 1 for one query. `cancel`, when set during a planner call, stops it.
  ///
  /// `problem_world`, when given, is the world of a problem: the scene's world with
  /// that problem's obstacles (it must outlive the grower). The query then counts
  /// as joined only by a roadmap path valid in it, and RunPlanner plans in it; the
  /// path it adds is valid in the scene's world too (obstacles only take space
  /// away), so the roadmap stays one for every environment, now with a route that
  /// avoids those obstacles. `time_s`, when positive, caps the planner's wall time.
  GrowResult grow(Graph& graph, const Configuration& q_start, const Configuration& q_goal,
                  const std::atomic<bool>* cancel = nullptr, const collision::CollisionWorld* problem_world = nullptr,
                  double time_s = 0);

  /// ULoop(q) as above (exposed for tests).
  bool usefulCycle(const Graph& graph, const Configuration& q) const;

  /// Does `graph` join q_start and q_goal -- through vertices and edges valid in
  /// `problem_world` when it is given -- without growing anything?
  bool joins(const Graph& graph, const Configuration& q_start, const Configuration& q_goal,
             const collision::CollisionWorld* problem_world = nullptr) const;

 private:
  /// Adds q as a vertex joined to its near vertices by valid straight edges;
  /// returns its id and counts the edges added.
  VertexId addConnected(Graph& graph, const Configuration& q, int& edges_added) const;
  /// Adds the states of a valid path from a (a vertex) sparsely, ending at vertex b.
  /// Its straight edges are checked in `w` (the world the path was planned in).
  void addSparse(Graph& graph, VertexId a, VertexId b, const std::vector<Configuration>& path, GrowResult& r,
                 const collision::CollisionWorld& w) const;
  /// Shortest roadmap distance a -> b, entering and leaving through the vertices
  /// within r that a and b see; infinity when the roadmap does not join them.
  /// With `problem_world`, only vertices and edges valid in it count.
  double roadmapDistance(const Graph& graph, const Configuration& a, const Configuration& b,
                         const collision::CollisionWorld* problem_world = nullptr) const;
  const RelaxationLadder& ladder(const collision::CollisionWorld& w);
  /// A vertex at distance 0 from q (within a rounding tolerance that scales with
  /// the scene), if any (so a query repeated adds nothing).
  std::optional<VertexId> existing(const Graph& graph, const Configuration& q) const;

  const collision::CollisionWorld& world_;
  GrowParams params_;
  std::uint64_t runs_ = 0;
  std::map<const collision::CollisionWorld*, std::unique_ptr<RelaxationLadder>> ladders_;
};

}  // namespace regrip::roadmap
