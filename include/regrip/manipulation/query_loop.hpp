#pragma once
// The outer loop of one manipulation query (paper III-D), over object paths:
//
//   for each object path (at most max_object_paths, within the time budget):
//     path   <- the object planner on the current costs (the bumps steer it)
//     search <- searchGraspSequence on it; each dead end bumps costs there
//     a complete sequence -> extract the plan; a switch that cannot be extracted
//                            is a dead end there: bump, refuse that grasp at that
//                            point, search the same path again
//     extracted -> unbump at evenly spaced points of the path; solved
//     max dead ends on the path (search and extraction together) -> next path
//
// "Each new planning attempt starts fresh, on a new solution trajectory, with only
// vertex costs persisting from run to run" (III-D). The loop sees the world only
// through QueryWorld, so tests script it (object paths, search models, extraction)
// and check the loop's decisions exactly; solve.hpp wires the real one.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "regrip/core/configuration.hpp"
#include "regrip/manipulation/grasp_sequence.hpp"

namespace regrip::manipulation {

/// An object path for the search, or why there is none.
struct ObjectPathCandidate {
  std::vector<Configuration> path;  ///< empty: none
  std::string why_none;             ///< when empty
};

/// Extraction of a complete sequence: ok, or the switch that failed.
struct ExtractOutcome {
  bool ok = false;
  int hold = -1;  ///< the hold whose grasp could not be reached (when !ok)
  std::string why;
};

class QueryWorld {
 public:
  virtual ~QueryWorld() = default;
  /// The next object path on the current costs (paper III-C).
  virtual ObjectPathCandidate planObjectPath() = 0;
  /// The search's model on `path`, one per path, living until the query ends (so
  /// several paths can be searched at once). Called from the loop's thread only.
  virtual SearchModel& searchModel(const std::vector<Configuration>& path) = 0;
  /// Up to `count` more object paths besides `first`, each unlike the ones before:
  /// planned on a scratch copy of the costs bumped along every path before it, so the
  /// learned costs themselves do not change. Default: none.
  virtual std::vector<ObjectPathCandidate> planAlternatives(const std::vector<Configuration>& /*first*/,
                                                            int /*count*/) {
    return {};
  }
  /// Cost bump (sign +1) or unbump (-1) at path distance s of `path` (III-C, III-D).
  virtual void bump(const std::vector<Configuration>& path, double s, double sign) = 0;
  /// Plan extraction for a complete sequence on `path`'s model.
  virtual ExtractOutcome extract(const std::vector<Configuration>& path, const std::vector<Hold>& holds) = 0;
  /// Refuse `grasp` of `arm` at path distance s on `path`'s model from now on.
  virtual void exclude(const std::vector<Configuration>& path, int arm, int grasp, double s) = 0;
  /// Seconds since the query began (the loop's time budget; a fake clock in tests).
  virtual double elapsed() const = 0;
};

struct QueryLoopParams {
  SearchParams search;         ///< m, dead ends per path (paper: 5), evaluation, threads
  int max_object_paths = 8;    ///< object paths tried before giving up
  double time_budget_s = 120;  ///< checked between searches [s]
  int unbump_points = 10;      ///< evenly spaced unbumps along a followed path (III-D)
  /// Object paths searched at once (beyond the paper, which "did not take that
  /// approach"): the lazy planner's path and alternatives to it (planAlternatives)
  /// are searched on threads; then, in that order, each one's dead ends bump the
  /// costs and the first complete sequence is extracted. 1: one path at a time.
  /// The result does not depend on the thread schedule.
  int parallel_paths = 1;
  /// @throws InputError naming the field for an invalid value.
  void validate() const;
};

enum class QueryStatus {
  kSolved,
  kNoObjectPath,  ///< the first object path could not be planned
  kPathsSpent,    ///< object paths tried (or the planner ran dry later), none followed
  kTimeBudget,    ///< the budget ran out first
};
const char* toString(QueryStatus s);

/// One object path tried.
struct PathAttempt {
  SearchStatus search = SearchStatus::kExhausted;  ///< of the last search on it
  int searches = 0;                                ///< 1 + searches again after extraction failures
  int dead_ends = 0;                               ///< search dead ends and extraction failures
  int extraction_failures = 0;
  int grasps_tested = 0;
  std::array<int, kGraspVerdicts> verdicts{};  ///< the grasp checks' answers (index: GraspVerdict)
  std::vector<double> dead_end_at;             ///< path distance of every dead end [metric units]
  int switches = 0;                            ///< of the extracted sequence
  bool solved = false;
  double length = 0;                                    ///< of the path [metric units]
  double object_s = 0, search_s = 0, extraction_s = 0;  ///< the paper's three stages on this path [s]
};

struct [[nodiscard]] QueryOutcome {
  QueryStatus status = QueryStatus::kNoObjectPath;
  std::string reason;  ///< one line for people when not solved
  std::vector<PathAttempt> attempts;
  std::vector<Hold> holds;          ///< the extracted sequence
  std::vector<Configuration> path;  ///< its object path
  bool solved() const { return status == QueryStatus::kSolved; }
};

/// Runs the loop above. Stage times are measured with `world.elapsed()`.
QueryOutcome runQuery(QueryWorld& world, const QueryLoopParams& params);

}  // namespace regrip::manipulation
