#include "regrip/manipulation/plan_identity.hpp"

namespace regrip::manipulation {

plan::PlanIdentityInputs planIdentity(const scene::Puzzle& puzzle, const scene::Problem& problem,
                                      const grasps::PuzzleRobot& robot) {
  plan::PlanIdentityInputs id;
  id.problem = problem.name;
  id.puzzle = {puzzle.scene.name, puzzle.scene.geometryHash(), scene::problemHash(problem)};
  id.robot = {robot.model->name(), robot::descriptionHash(*robot.model), robot.X_WR, robot.file.string()};
  for (const auto& g : robot.grasps.grasps)
    for (const auto& arm : robot.model->arms())
      if (g.forArm(arm.name)) id.grasps.push_back({arm.name, g.id, g.grasp_pose, g.opening, g.pre_grasp_opening});
  id.grasp_set_hash = robot.grasps.hash();
  id.grasp_set_file = robot.grasps.file.string();
  return id;
}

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
  in.identity = planIdentity(puzzle, problem, robot);
  return in;
}

}  // namespace regrip::manipulation
