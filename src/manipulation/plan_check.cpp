#include "regrip/manipulation/plan_check.hpp"

namespace regrip::manipulation {

plan::ValidationInputs validationInputs(const scene::Puzzle& puzzle, const scene::Problem& problem,
                                        const grasps::PuzzleRobot& robot, const collision::CollisionWorld& world) {
  plan::ValidationInputs in;
  in.model = robot.model;
  in.X_WR = robot.X_WR;
  in.world = &world;
  in.start = problem.start;
  in.goal = problem.goal;
  for (const auto& g : robot.grasps.grasps) {
    in.grasps[g.id] = g.grasp_pose;
    in.grasp_openings[g.id] = g.opening;
  }
  in.touch_max_gap = robot.grasps.touch.max_gap;
  in.touch_max_depth = robot.grasps.touch.max_depth;
  in.puzzle = {puzzle.scene.name, puzzle.scene.geometryHash()};
  in.problem = problem.name;
  return in;
}

}  // namespace regrip::manipulation
