#pragma once
// The robot side of a puzzle bundle: robot.yaml names the robot (URDF + groups
// file) and the pose of its root link in the fixed object's frame; grasps.yaml is
// the grasp set of the movable object (formats in docs/robot.md).
#include <filesystem>
#include <memory>

#include "regrip/grasps/grasp_set.hpp"
#include "regrip/grasps/touch.hpp"
#include "regrip/robot/model.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::grasps {

struct PuzzleRobot {
  std::filesystem::path file;  ///< robot.yaml
  std::shared_ptr<const robot::RobotModel> model;
  Configuration X_WR;  ///< the robot's root link in the world (the fixed object's frame)
  GraspSet grasps;
  TouchReport touch;  ///< the touch check of `grasps` against the scene's movable object (it passed)
};

/// Whether loadPuzzleRobot reads <puzzle dir>/grasps.yaml: kSkip for a caller that
/// brings its own set (useGraspSet) or makes one (`grasps generate`), so the
/// puzzle's own set need neither exist nor fit.
enum class PuzzleGrasps { kLoad, kSkip };

/// Reads the robot file (empty: <puzzle dir>/robot.yaml, the puzzle's own
/// placement), the robot it names and <puzzle dir>/grasps.yaml, and checks them
/// against each other and against the scene (robot name, object). Paths in the
/// robot file are relative to its own directory. The grasp set must pass the touch
/// check (grasps/touch.hpp) against the scene's movable object. Another robot file places the
/// same or another robot elsewhere (data/puzzles/ring_card/robot_far.yaml;
/// docs/robot.md, "Placements").
/// @throws InputError naming the file and the field (a missing file too).
PuzzleRobot loadPuzzleRobot(const scene::Puzzle& puzzle, const std::filesystem::path& robot_file = {},
                            PuzzleGrasps grasps = PuzzleGrasps::kLoad);

/// The robot file loadPuzzleRobot reads: `robot_file`, or <puzzle dir>/robot.yaml when empty.
std::filesystem::path puzzleRobotFile(const scene::Puzzle& puzzle, const std::filesystem::path& robot_file = {});

/// Gives `robot` the grasp set in `file` instead of its own (`--grasps FILE`),
/// checked as loadPuzzleRobot checks <puzzle dir>/grasps.yaml, the touch check included.
/// @throws InputError naming the file and the field (for a grasp that does not fit
/// the object: its index, id, arm and the measured gap or depth).
void useGraspSet(PuzzleRobot& robot, const scene::Puzzle& puzzle, const std::filesystem::path& file);

/// The bundled robots' directory (data/robots).
std::filesystem::path bundledRobotsDir();

}  // namespace regrip::grasps
