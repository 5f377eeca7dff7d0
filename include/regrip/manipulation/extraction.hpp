#pragma once
// Plan extraction (paper III-D, "extraction"): arm motions for a complete grasp
// sequence, and the timed two-arm plan that results (plan/plan.hpp). Run only once
// the search has found a sequence that reaches the end of the object path.
//
// For each hold, in order (docs/architecture.md, "solve"):
//   transit   the incoming arm opens to its pre-grasp opening and moves, in joint
//             space (arm_planning: straight if free, else OMPL), to its pre-grasp;
//             the other arm holds the object (or, for the first grasp, waits at
//             home with the object at rest at the start);
//   approach  straight tool line to the grasp (grasps::followToolLine);
//   grasp / handoff   the gripper closes: once closed the arm holds (both, at a
//             hand-off);
//   release, retreat  the previous holder opens (no longer holding) and leaves
//             along its retreat line;
//   park      it moves home only when staying would block the transfer;
//   transfer  the holder follows the object path with the joints the search found.
// After the last hold the object is released at the goal, the arm retreats and
// parks. A switch whose transit cannot be planned is reported (the search treats
// it as a dead end there). Every motion written is certified free between its
// points (docs/collision.md); one that is not fails its switch the same way.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "regrip/arm_planning/arm_motion.hpp"
#include "regrip/manipulation/grasp_layer_model.hpp"
#include "regrip/plan/plan.hpp"

namespace regrip::manipulation {

/// Arm motion parameters for transits and parks: a full-robot collision check
/// costs tens of microseconds, so the check budget is 20,000 (about a second),
/// not arm_planning's generic default; the wall-time guards only end runaway work.
/// They must not bind in normal use, or the plan depends on the machine's load:
/// shortcutting with certified motions takes 1-2 s on a loaded machine, so its
/// guard is arm_planning's 10 s, not less.
inline arm_planning::ArmMotionParams extractionArmParams() {
  arm_planning::ArmMotionParams p;
  p.check_budget = 20000;
  p.time_budget_s = 30.0;
  return p;
}

struct ExtractionParams {
  arm_planning::ArmMotionParams arm = extractionArmParams();  ///< transit and park motions
  plan::TimingParams timing;                                  ///< timing with the joints' velocity and acceleration limits
  /// Points are inserted so no joint moves more than this between two plan points
  /// [rad]: well below the validator's jump bound (plan::ValidationParams).
  double max_joint_step = 0.05;
  /// Approach and retreat lines (IK-tracked every few mm) are written through fewer
  /// points: a point is dropped when it lies within this of the straight joint segment
  /// through its neighbours kept [rad, every joint]. The robot stops at every point
  /// where the joint path bends (docs/formats.md, "Timing"), so fewer points are a
  /// faster plan; the segments are certified, and a line whose thinned version is not
  /// is written through all its points. 0: every point.
  double tool_line_tolerance = 2e-4;
  /// Every motion written is certified free (collision/certified_motion.hpp): the
  /// arm planner's motions, the tool lines, the gripper motions, the transfer.
  collision::CertifyParams certify;
  /// Fault injection for tests: called on every extracted plan before `solve`
  /// validates it (a plan it corrupts must be refused, never reported solved).
  std::function<void(plan::Plan&)> corrupt;
  /// @throws InputError naming the field for an invalid value.
  void validate() const;
};

/// A switch that extraction could not carry out.
struct ExtractionFailure {
  int hold = -1;  ///< index of the hold whose grasp could not be reached
  int arm = -1, grasp = -1;
  double s = 0;  ///< path distance of the switch
  std::string why;
};

struct [[nodiscard]] Extraction {
  bool ok = false;
  /// Points and segments (problem, puzzle, robot, joint names and summary are the caller's).
  plan::Plan plan;
  std::optional<ExtractionFailure> failure;
  /// Per plan point: the index of the hold whose switch wrote it (a validator's
  /// violation there fails that switch).
  std::vector<int> point_hold;
  int transits_planned = 0;  ///< motions that needed OMPL (not straight)
  int parks = 0;             ///< releases after which the arm had to move home
};

/// Extracts the plan for `holds` (a complete sequence on `model`'s path, from
/// searchGraspSequence). Arm motion planning uses OMPL's global generator: seed it
/// once per process (roadmap::seedOmpl) for repeatable plans.
Extraction extractPlan(const GraspLayerModel& model, const std::vector<Hold>& holds,
                       const ExtractionParams& params = {});

}  // namespace regrip::manipulation
