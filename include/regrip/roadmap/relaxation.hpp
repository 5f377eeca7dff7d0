#pragma once
// The narrow-passage method behind RunPlanner when a roadmap is grown without an
// operator (docs/roadmap.md, "Growth without an operator"): iterative relaxation of
// constraints (Bayazit, Xie and Amato, "Iterative relaxation of constraints", 2005;
// Hsu et al. on dilated free space).
//
// Every body of the world -- the fixed object, the obstacles and the movable object
// -- is eroded (geometry/erosion.hpp), which widens every passage between them by
// the sum of the two depths. Level s in [0, 1] erodes body b by
//     s * min(wall_fraction * thinnestWall(b), length_fraction * L),
// so a thin card loses less than a bulky stand, nothing turns inside out, and the
// whole method scales with the scene's L. Level 1 is solved with an OMPL planner
// (RRTConnect with a range near L). Its path is then tightened level by level down
// to 0, the real world: at each level the path is walked at the motion resolution,
// and every stretch that has become invalid is replanned locally, between the
// valid states either side of it, in a window that doubles until a local plan is
// found. A step that cannot be repaired is halved (a level between the two is made
// and tightened to first), up to `max_halvings` times. Nothing in here knows the
// puzzle: only shapes, their thickness and L.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "regrip/collision/world.hpp"

namespace regrip::roadmap {

struct RelaxationParams {
  int levels = 4;              ///< relaxed levels above the real world: s = 1, (levels-1)/levels, ..., 1/levels, then 0
  double wall_fraction = 0.4;  ///< depth at s = 1 as a fraction of a body's thinnest wall (< 0.5)
  double length_fraction = 0.1;  ///< and at most this fraction of L
  std::optional<double> range;   ///< planner range [metric units]; unset: 0.4 L
  std::string planner = "RRTConnect";
  std::uint64_t solve_checks = 1'500'000;  ///< collision checks for the plan at level 1
  std::uint64_t repair_checks = 40'000;    ///< per local repair attempt (times the window's doubling)
  int max_window_doublings = 7;            ///< window of 2, 4, ..., 2^(max) resolution steps either side
  int max_halvings = 3;                    ///< a failed step s -> s' is retried through (s + s') / 2, this deep

  /// @throws InputError naming the field for a value out of range.
  void validate() const;
};

enum class RelaxationStatus {
  kSolved,         ///< a path valid in the real world
  kUnsolvedAtTop,  ///< no plan even at level 1 within its budget
  kRepairFailed,   ///< a stretch could not be repaired at some level (RelaxationRun::level)
  kTimeout,        ///< the wall-time guard fired
  kCancelled,
};
const char* toString(RelaxationStatus s);

struct RelaxationRun {
  RelaxationStatus status = RelaxationStatus::kUnsolvedAtTop;
  bool solved() const { return status == RelaxationStatus::kSolved; }
  std::vector<Configuration> path;  ///< valid in the real world when solved
  double level = 1;                 ///< the last level reached (0 when solved)
  int repairs = 0;                  ///< local replans made
  std::uint64_t state_checks = 0;   ///< collision checks over every level
  double seconds = 0;
};

/// Where a plan is, reported after the top-level solve and after every level it
/// reaches (RelaxationLadder::plan's `progress`; for progress lines, not results).
struct RelaxationProgress {
  double level = 1;  ///< the level the path is valid at now
  int repairs = 0;   ///< local replans so far
  double seconds = 0;
};
using RelaxationProgressFn = std::function<void(const RelaxationProgress&)>;

/// The relaxed worlds of one real world, made once and reused across queries.
class RelaxationLadder {
 public:
  /// `world` must outlive the ladder.
  RelaxationLadder(const collision::CollisionWorld& world, RelaxationParams params = {});
  ~RelaxationLadder();

  const RelaxationParams& params() const { return params_; }
  int levelCount() const { return params_.levels; }
  /// s of level index k: k = levels is s = 1, k = 0 the real world.
  double levelValue(int k) const { return double(k) / params_.levels; }
  /// The world of level index k (0: the real world itself).
  const collision::CollisionWorld& world(int k) const { return worldAt(levelValue(k)); }
  /// The world at level s in [0, 1] (made on first use and kept; 0: the real world).
  const collision::CollisionWorld& worldAt(double s) const;
  /// The depth body `name` is eroded by at s = 1 [m].
  double depthAtTop(const std::string& name) const;

  /// Plans start -> goal (both valid in the real world) within `time_s` seconds.
  /// Its random choices come from OMPL's process-wide generator (seedOmpl).
  RelaxationRun plan(const Configuration& start, const Configuration& goal, double time_s,
                     const std::atomic<bool>* cancel = nullptr, const RelaxationProgressFn& progress = {}) const;

  /// One tightening step (exposed for tests): `path`, valid at a higher level, made
  /// valid at level s by local replanning; false (path unchanged) when a stretch
  /// cannot be repaired.
  bool tighten(double s, std::vector<Configuration>& path, int& repairs, double time_s,
               const std::atomic<bool>* cancel) const;

 private:
  const collision::CollisionWorld& real_;
  RelaxationParams params_;
  double range_;
  std::vector<std::pair<std::string, double>> top_depths_;
  mutable std::map<double, std::unique_ptr<collision::CollisionWorld>> worlds_;  // by s > 0
};

}  // namespace regrip::roadmap
