#pragma once
// The plan validator's inputs from the puzzle (plan/validate.hpp): what `regrip solve`
// checks its own plan with before it reports it solved, and what `regrip plan
// validate` reads -- the same values from the same files, none from the planner.
#include "regrip/collision/world.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/plan/validate.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::manipulation {

/// `world` is the problem's full world (scene + obstacles, the object movable);
/// the result points at it and at nothing else the caller holds.
plan::ValidationInputs validationInputs(const scene::Puzzle& puzzle, const scene::Problem& problem,
                                        const grasps::PuzzleRobot& robot, const collision::CollisionWorld& world);

}  // namespace regrip::manipulation
