#pragma once
// Verifying a grasp sequence on a SearchModel: the least work that confirms a
// sequence the search found, without searching (docs/architecture.md, "regrip
// solve"; docs/benchmarks.md, "Manipulation level"). For every hold in order:
//   - its grasp is re-checked at its start point (checkGrasp): without a holder
//     for the first hold, with the previous hold on its grasp at the switch for
//     every later one (both arms on the object, approach and retreat);
//   - it is followed from there (follow) up to its claimed end, and must reach it;
//   - the last hold must be able to let go at the end of the path (canLetGo).
// The holds must also chain: the first starts at 0, each starts where the
// previous one ends, the last ends at the end of the path, and the object changes
// hands at every switch (another arm takes over).
//
// The benchmark compares the search's grasp selection time with this (the
// search's overhead, issue 9's goal "at most 3x"); on a deterministic model (the
// real one seeds every check by its coordinates) a sequence found by the
// sequential search verifies exactly.
#include <string>
#include <vector>

#include "regrip/manipulation/grasp_sequence.hpp"

namespace regrip::manipulation {

struct VerifyParams {
  /// A follow may stop this far short of a hold's claimed end and still count as
  /// reaching it [metric units]: lockstep evaluation restarts the discretisation
  /// at chunk boundaries, so its reaches differ from one follow by less than a
  /// resolution step (grasp_sequence.hpp, Evaluation). 0 asks for the exact end.
  double reach_tolerance = 1e-9;
  /// @throws InputError naming the field for an invalid value.
  void validate() const;
};

enum class VerifyStatus {
  kHolds,         ///< every hold re-checked and followed to its end; the last lets go
  kEmpty,         ///< no holds
  kBroken,        ///< the holds do not chain from 0 to the end of the path, or an arm hands to itself
  kGraspRefused,  ///< a hold's grasp is refused at its start point
  kShortReach,    ///< a hold's arm cannot follow as far as the hold claims
  kCannotLetGo,   ///< the last holder cannot let go at the end
};
const char* toString(VerifyStatus s);

/// What was re-checked for one hold.
struct HoldVerification {
  int hold = -1;
  GraspVerdict verdict = GraspVerdict::kNoIk;  ///< checkGrasp at the hold's start
  double reach = 0;                            ///< where following stopped (when the grasp was feasible)
  FollowStop stop = FollowStop::kEndOfPath;
};

struct [[nodiscard]] SequenceVerification {
  VerifyStatus status = VerifyStatus::kEmpty;
  int failed_hold = -1;                 ///< the first hold that does not verify (-1: none or kEmpty)
  std::string why;                      ///< one line for people when it does not hold
  std::vector<HoldVerification> holds;  ///< re-checked holds, up to and including the failed one
  int grasp_checks = 0, follows = 0;    ///< model calls made
  bool holds_up() const { return status == VerifyStatus::kHolds; }
};

/// Verifies `holds` (a complete sequence from searchGraspSequence) on `model`.
SequenceVerification verifySequence(const SearchModel& model, const std::vector<Hold>& holds,
                                    const VerifyParams& params = {});

}  // namespace regrip::manipulation
