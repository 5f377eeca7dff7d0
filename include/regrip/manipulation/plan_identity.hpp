#pragma once
// What a plan records of the inputs it was made with, and what the validator is
// given, both from the puzzle, the problem and the robot as a command loaded them
// (docs/formats.md, "Plan"): `solve` stamps its plan with planIdentity, `plan
// validate` and `view` check a plan against it (plan/identity.hpp), so the three
// can never disagree on what "the same robot file and grasp set" means.
#include "regrip/collision/world.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/plan/identity.hpp"
#include "regrip/plan/validate.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::manipulation {

/// The identity of `problem` of `puzzle` planned with `robot` (its robot file, model,
/// placement and grasp set): scene name and geometry hash, scene::problemHash,
/// robot::descriptionHash, X_WR, every grasp of the set for every arm it is for,
/// GraspSet::hash().
plan::PlanIdentityInputs planIdentity(const scene::Puzzle& puzzle, const scene::Problem& problem,
                                      const grasps::PuzzleRobot& robot);

/// What plan::validatePlan needs to check a plan for `problem`: the robot's model
/// and placement, `world` (puzzle.worldFor(problem), which must outlive the result),
/// the problem's start and goal, the grasp poses by id, planIdentity.
plan::ValidationInputs validationInputs(const scene::Puzzle& puzzle, const scene::Problem& problem,
                                        const grasps::PuzzleRobot& robot, const collision::CollisionWorld& world);

}  // namespace regrip::manipulation
