#pragma once
// What a plan was made with (docs/formats.md, "Plan": `puzzle`, `robot`, `grasps`,
// `grasp_set_hash`), checked against what a command loaded: a plan made for another
// scene, problem, robot, robot placement or grasp set is refused before anything is
// validated or drawn, with a message that says which option to pass (`--robot FILE`,
// `--grasps FILE`) or to solve again. The plan layer knows no scene or grasp set:
// the caller passes their hashes and values in (manipulation::planIdentity makes
// them from the puzzle, the problem and the robot).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "regrip/plan/plan.hpp"

namespace regrip::plan {

/// What a command loaded, as a plan records it.
struct PlanIdentityInputs {
  std::string problem;  ///< the loaded problem's name
  PuzzleIdentity puzzle;
  RobotIdentity robot;  ///< robot_file: the loaded robot file (named in messages)
  /// Every grasp of the loaded set, once per arm it is for (GraspSet::forArm), in
  /// the set's order.
  std::vector<PlanGrasp> grasps;
  std::string grasp_set_hash;
  std::string grasp_set_file;  ///< the loaded set's file (named in messages)
};

/// The inputs as a plan file's identity fields (`problem`, `puzzle`, `robot`,
/// `grasps`, `grasp_set_hash`; docs/formats.md, "Plan"), `grasps` listing every
/// grasp of the set: what `regrip plan identity` prints for a program that writes
/// plans for regrip to copy from.
nlohmann::json toJson(const PlanIdentityInputs& inputs);

/// Gives `plan` the identity of `inputs`: problem, puzzle, robot, grasp set hash,
/// and as `grasps` those of `inputs.grasps` its points hold, in the order of first
/// use. @throws std::logic_error when a point holds a grasp `inputs` lack.
void setPlanIdentity(Plan& plan, const PlanIdentityInputs& inputs);

/// @throws InputError (field "puzzle") when the plan is for another scene than `puzzle`.
void checkPuzzle(const Plan& plan, const PuzzleIdentity& puzzle);

/// Refuses a plan made with other inputs than `inputs`, in this order, naming the
/// plan's field: `puzzle` (another scene), `problem`, `puzzle.problem_hash` (the
/// problem's start, goal or obstacles changed since), `robot.name`,
/// `robot.description_hash` (another URDF, groups file, SRDF or mesh),
/// `robot.base_pose` (another placement: "pass --robot <the plan's robot file>"),
/// `grasps[i]...` (a grasp the loaded set lacks or gives otherwise: "pass --grasps"),
/// `grasp_set_hash` (another set, even when the grasps used agree). Poses agree
/// within 1e-9 m and 1e-9 rad, openings within 1e-12 m (what a JSON round trip keeps).
/// @throws InputError with file "" (the caller names the plan file).
void checkPlanIdentity(const Plan& plan, const PlanIdentityInputs& inputs);

}  // namespace regrip::plan
