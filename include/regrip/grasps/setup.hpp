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

/// Reads the robot file (empty: <puzzle dir>/robot.yaml, the puzzle's own
/// placement), the robot it names and <puzzle dir>/grasps.yaml, and checks them
/// against each other and against the scene (robot name, object). Paths in the
/// robot file are relative to its own directory. Another robot file places the
/// same or another robot elsewhere (data/puzzles/ring_card/robot_far.yaml;
/// docs/robot.md, "Placements").
/// @throws InputError naming the file and the field (a missing file too).
PuzzleRobot loadPuzzleRobot(const scene::Puzzle& puzzle, const std::filesystem::path& robot_file = {});

/// What a robot file names, read without a puzzle: the robot's name, its URDF,
/// groups file and the load options (SRDF `srdf`, `joint_limits: soft|hard`,
/// `package_path`), paths resolved against the robot file's directory.
struct RobotFiles {
  std::string robot;
  std::filesystem::path urdf, groups;
  robot::LoadOptions options;
};
/// @throws InputError naming the file and the field.
RobotFiles readRobotFiles(const std::filesystem::path& robot_file);

/// The robot file loadPuzzleRobot reads: `robot_file`, or <puzzle dir>/robot.yaml when empty.
std::filesystem::path puzzleRobotFile(const scene::Puzzle& puzzle, const std::filesystem::path& robot_file = {});

/// Gives `robot` the grasp set in `file` instead of its own (`--grasps FILE`),
/// checked as loadPuzzleRobot checks <puzzle dir>/grasps.yaml.
/// @throws InputError naming the file and the field.
void useGraspSet(PuzzleRobot& robot, const scene::Puzzle& puzzle, const std::filesystem::path& file);

/// The bundled robots' directory (data/robots).
std::filesystem::path bundledRobotsDir();

}  // namespace regrip::grasps
