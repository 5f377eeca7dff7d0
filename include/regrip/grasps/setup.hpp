#pragma once
// The robot side of a puzzle bundle: robot.yaml names the robot (URDF + groups
// file) and the pose of its root link in the fixed object's frame; grasps.yaml is
// the grasp set of the movable object (formats in docs/robot.md).
#include <filesystem>
#include <memory>

#include "regrip/grasps/grasp_set.hpp"
#include "regrip/robot/model.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::grasps {

struct PuzzleRobot {
  std::filesystem::path file;  ///< robot.yaml
  std::shared_ptr<const robot::RobotModel> model;
  Configuration X_WR;  ///< the robot's root link in the world (the fixed object's frame)
  GraspSet grasps;
};

/// Reads <puzzle dir>/robot.yaml, the robot it names and <puzzle dir>/grasps.yaml,
/// and checks them against each other and against the scene (robot name, object).
/// @throws InputError naming the file and the field.
PuzzleRobot loadPuzzleRobot(const scene::Puzzle& puzzle);

/// Gives `robot` the grasp set in `file` instead of its own (`--grasps FILE`),
/// checked as loadPuzzleRobot checks <puzzle dir>/grasps.yaml.
/// @throws InputError naming the file and the field.
void useGraspSet(PuzzleRobot& robot, const scene::Puzzle& puzzle, const std::filesystem::path& file);

/// The bundled robots' directory (data/robots).
std::filesystem::path bundledRobotsDir();

}  // namespace regrip::grasps
