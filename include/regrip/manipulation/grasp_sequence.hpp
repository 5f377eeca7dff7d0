#pragma once
// The grasp-sequence search of paper section III-D: given one object path
// candidate, find a sequence of holds -- an arm holding one of its grasps over a
// stretch of the path -- that takes the object from the start to the end of the
// path, handing it from arm to arm where the holder cannot go on.
//
//  - The first hold is chosen at the path's start among every arm's grasps; it
//    counts as a switch (paper Table I: "the number includes the first grasp").
//  - A hold ends where its arm cannot go on (no IK, an IK jump, a collision). At
//    that point y, the last feasible state, the other arm's grasps are ranked by
//    suggestion strength s(g, y) (section III-B); the first m are tested for
//    continuation -- feasible at y while the holder still holds, then followed --
//    and the longest continuation wins. When none of them continues there, the
//    first m are tried at points a little before y along the holder's track
//    (handoff_backoffs); only when none of those continues are more tested, the
//    next m in rank at each point in turn, block after block, until one
//    continues ("if they fail to continue on the trajectory, we inspect other
//    grasps"). A continuation must go beyond the holder's reach.
//  - A dead end (no grasp continues at y) backtracks to the previous selection
//    point, which takes its next option in order of continuation; a selection
//    point whose options are all spent is a dead end in turn. Every dead end is
//    reported (the caller bumps roadmap costs there); after `max_dead_ends` the
//    search gives up on this path (the caller plans another one, steered away by
//    the bumps).
//
// The search only sees a SearchModel: ranking, grasp checks and path following.
// The real model (grasp_layer_model.hpp) answers with IK and collision checks;
// the tests answer from a script, so the search logic is tested exactly (as
// MoveIt Task Constructor tests its stages against mock-ups).
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "regrip/robot/kinematics.hpp"

namespace regrip::manipulation {

using robot::ArmVector;

/// An arm on its grasp at path distance s [metric units along the object path].
struct ArmOnPath {
  int arm = -1;
  int grasp = -1;
  double s = 0;
  ArmVector q = ArmVector::Zero();  ///< the arm's joints there
};

/// One grasp of one arm, with its suggestion strength at the selection point.
struct RankedGrasp {
  int arm = -1;
  int grasp = -1;
  double strength = 0;
};

/// Why a grasp cannot be taken at a point (kFeasible when it can).
enum class GraspVerdict { kFeasible, kOutOfReach, kNoIk, kCollision, kApproachBlocked, kRetreatBlocked, kExcluded };
const char* toString(GraspVerdict v);

struct [[nodiscard]] GraspCheck {
  GraspVerdict verdict = GraspVerdict::kNoIk;
  ArmVector q = ArmVector::Zero();  ///< joints at the grasp, when feasible
  std::string detail;               ///< the colliding pair, for reports
  bool feasible() const { return verdict == GraspVerdict::kFeasible; }
};

/// Why following stopped.
enum class FollowStop { kEndOfPath, kLimit, kNoIk, kIkJump, kCollision };
const char* toString(FollowStop s);

/// The holding arm's joints along a followed stretch: s[i] path distances, q[i]
/// joints, from the stretch's start (i = 0) to its last feasible state.
struct Track {
  std::vector<double> s;
  std::vector<ArmVector> q;
};

struct [[nodiscard]] FollowResult {
  double reach = 0;  ///< path distance of the last feasible state
  FollowStop stop = FollowStop::kEndOfPath;
  Track track;
  ArmVector q = ArmVector::Zero();  ///< joints at `reach`
};

/// What the search asks of the world. Methods may be called concurrently from
/// several threads (SearchParams::threads) and must then answer as if called alone:
/// the same call gives the same answer, whatever the order or thread.
class SearchModel {
 public:
  virtual ~SearchModel() = default;
  virtual int armCount() const = 0;
  /// Length of the object path [metric units].
  virtual double pathLength() const = 0;
  /// Grasps of `arm` (every arm when arm < 0) ranked by descending suggestion
  /// strength at path distance s; ties in a fixed order.
  virtual std::vector<RankedGrasp> rank(double s, int arm) const = 0;
  /// Can `arm` take `grasp` at s? Without a holder every other arm is parked; with
  /// one (a hand-off), the holder keeps its grasp there, both arms on the object:
  /// the incoming approach and the holder's retreat must be possible too.
  virtual GraspCheck checkGrasp(int arm, int grasp, double s, const ArmOnPath* holder) const = 0;
  /// Follows the path from `from` (the arm on its grasp), the other arms parked,
  /// until it cannot go on or reaches path distance `until`.
  virtual FollowResult follow(const ArmOnPath& from, double until) const = 0;
  /// Can the arm, on its grasp at the end of the path (the goal), open and leave
  /// (its retreat)? A hold that reaches the end but cannot let go there must hand
  /// the object over before the end.
  virtual bool canLetGo(const ArmOnPath& /*at_end*/) const { return true; }
};

/// How the m candidates of a selection point are evaluated. Against a model whose
/// follow() is additive (following to a then on to b = following to b) all give
/// the same holds; they differ in the work done and the wall time. The real model
/// restarts its discretisation at a chunk boundary, so lockstep reaches can differ
/// from sequential ones by less than one resolution step.
enum class Evaluation {
  kSequential,  ///< one after the other, each followed to its end (the paper)
  kLockstep,    ///< all followed together, chunk by chunk, stopped once the longest is decided
};

struct SearchParams {
  /// Grasps tested at a selection point before any other (paper: m = 8); 0 = all
  /// (the paper's m = infinity baseline).
  int m = 8;
  /// Dead ends on one path before the search gives up on it (paper: 5).
  int max_dead_ends = 5;
  Evaluation evaluation = Evaluation::kSequential;
  /// Worker threads for the candidates of one selection point (1: the calling
  /// thread only; 0: all cores). Results do not depend on it.
  int threads = 1;
  /// Hand-off points backed off from the holder's last feasible state along its
  /// track, tried in order after it (paper III-D hands off "at" the point where the
  /// holder cannot go on; there it often sits at a joint limit or the edge of its
  /// reach, where it cannot retreat -- a little earlier it can).
  int handoff_backoffs = 2;
  double handoff_backoff_step = 0.02;  ///< spacing of those points [metric units]
  /// Lockstep chunk: path distance every live candidate advances per round [metric units].
  double lockstep_chunk = 0.02;
  /// A continuation must reach at least this much beyond the hand-off point to
  /// count [metric units]: every hold makes progress, so the search terminates.
  double min_progress = 1e-6;
  /// @throws InputError naming the field for an invalid value.
  void validate() const;
};

/// One stretch of the sequence: `arm` holds `grasp` from path distance `from` to `to`.
struct Hold {
  int arm = -1;
  int grasp = -1;
  double from = 0, to = 0;
  ArmVector q_from = ArmVector::Zero();  ///< joints at `from` (the grasp check's answer)
  FollowStop stop = FollowStop::kEndOfPath;
  Track track;
};

inline constexpr int kGraspVerdicts = 7;  ///< GraspVerdict values

struct SearchStats {
  int selections = 0;     ///< selection points opened (the first grasp included)
  int grasps_tested = 0;  ///< checkGrasp calls
  /// checkGrasp answers by verdict (index: GraspVerdict): why grasps were refused.
  std::array<int, kGraspVerdicts> verdicts{};
  int follows = 0;  ///< follow calls (lockstep: one per candidate and round)
  int dead_ends = 0;
  double followed = 0;    ///< path distance followed over all candidates [metric units]
  int cannot_let_go = 0;  ///< candidates that reached the end but could not let go there
};

enum class SearchStatus {
  kComplete,   ///< a sequence reaches the end of the path
  kDeadEnds,   ///< max_dead_ends reached: plan another object path
  kExhausted,  ///< every option at the start is spent
};
const char* toString(SearchStatus s);

struct [[nodiscard]] SearchResult {
  SearchStatus status = SearchStatus::kExhausted;
  std::vector<Hold> holds;        ///< the sequence, start to end (kComplete)
  std::vector<double> dead_ends;  ///< path distance of every dead end, in order
  SearchStats stats;
  int switches() const { return int(holds.size()); }
  bool complete() const { return status == SearchStatus::kComplete; }
};

/// Called at each dead end with its path distance (the caller bumps costs there).
using DeadEndFn = std::function<void(double s)>;

/// The search of section III-D on one object path.
SearchResult searchGraspSequence(const SearchModel& model, const SearchParams& params,
                                 const DeadEndFn& on_dead_end = {});

}  // namespace regrip::manipulation
