#pragma once
// The robot side of a puzzle bundle: robot.yaml names the robot (URDF + groups
// file) and the pose of its root link in the fixed object's frame; grasps.yaml is
// the grasp set of the movable object (formats in docs/robot.md).
#include <filesystem>
#include <memory>
#include <vector>

#include "regrip/grasps/grasp_set.hpp"
#include "regrip/grasps/touch.hpp"
#include "regrip/io/yaml_reader.hpp"
#include "regrip/robot/model.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::grasps {

struct PuzzleRobot {
  std::filesystem::path file;  ///< robot.yaml
  std::shared_ptr<const robot::RobotModel> model;
  Configuration X_WR;  ///< the robot's root link in the world (the fixed object's frame)
  GraspSet grasps;
  /// The grasp set the robot file names (`grasps:`), else <puzzle dir>/grasps.yaml: what
  /// `grasps` is unless --grasps replaced it.
  std::filesystem::path default_grasps;
  TouchReport touch;  ///< the touch check of `grasps` against the scene's movable object (it passed)
};

/// Whether loadPuzzleRobot reads <puzzle dir>/grasps.yaml: kSkip for a caller that
/// brings its own set (useGraspSet) or makes one (`grasps generate`), so the
/// puzzle's own set need neither exist nor fit.
enum class PuzzleGrasps { kLoad, kSkip };

/// Reads the robot file (empty: <puzzle dir>/robot.yaml, the puzzle's own
/// placement), the robot it names and its grasp set (the file's `grasps:`, else
/// <puzzle dir>/grasps.yaml), and checks them against each other and against the
/// scene (the object; the robot's name only for the puzzle's own robot.yaml, which
/// must name scene.yaml's robot: another robot file may bring another robot). Paths in the
/// robot file are relative to its own directory or package:// URIs; without
/// `urdf:` the robot is found by name on robotSearchPath. The grasp set must pass the
/// touch check (grasps/touch.hpp) against the scene's movable object. Another robot file places the
/// same or another robot elsewhere (data/puzzles/ring_card/robot_far.yaml;
/// docs/robot.md, "Placements").
/// `package_path`: directories holding ROS packages (`--package-path`), searched
/// before the robot file's own `package_path` and the environment's
/// (robot::LoadOptions::package_path; docs/robot.md, "URDF support").
/// @throws InputError naming the file and the field (a missing file too).
PuzzleRobot loadPuzzleRobot(const scene::Puzzle& puzzle, const std::filesystem::path& robot_file = {},
                            const std::vector<std::filesystem::path>& package_path = {},
                            PuzzleGrasps grasps = PuzzleGrasps::kLoad);

/// What a robot file names, read without a puzzle: the robot's name, its URDF,
/// groups file and the load options (SRDF `srdf`, `joint_limits: soft|hard`,
/// `package_path`), paths resolved against the robot file's directory.
struct RobotFiles {
  std::string robot;
  std::filesystem::path urdf, groups;
  std::filesystem::path grasps;  ///< `grasps:`, the robot's own grasp set; empty: the puzzle's grasps.yaml
  robot::LoadOptions options;
};
/// @throws InputError naming the file and the field.
RobotFiles readRobotFiles(const std::filesystem::path& robot_file,
                          const std::vector<std::filesystem::path>& package_path = {});

/// The robot file loadPuzzleRobot reads: `robot_file`, or <puzzle dir>/robot.yaml when empty.
std::filesystem::path puzzleRobotFile(const scene::Puzzle& puzzle, const std::filesystem::path& robot_file = {});

/// Gives `robot` the grasp set in `file` instead of its own (`--grasps FILE`),
/// checked as loadPuzzleRobot checks <puzzle dir>/grasps.yaml, the touch check included.
/// @throws InputError naming the file and the field (for a grasp that does not fit
/// the object: its index, id, arm and the measured gap or depth).
void useGraspSet(PuzzleRobot& robot, const scene::Puzzle& puzzle, const std::filesystem::path& file);

/// The bundled robots' directory: $REGRIP_DATA_DIR/robots, else the data/robots
/// directory compiled in (REGRIP_DATA_DIR, the source tree's or the installed one).
std::filesystem::path bundledRobotsDir();

/// Where a robot file without `urdf:` finds robot <name> (the directory
/// <entry>/<name>/ holding <name>.urdf and groups.yaml), in order: the robot file's
/// ../../robots (a puzzle in data/puzzles/<p>/ beside data/robots/), every entry of
/// REGRIP_ROBOT_PATH (':'-separated, empty entries skipped), bundledRobotsDir().
/// docs/robot.md, "Finding the robot".
std::vector<std::filesystem::path> robotSearchPath(const std::filesystem::path& robot_file_dir);

/// A file named by a robot file's `urdf:` or `groups:` (`field`): a path relative
/// to `robot_file_dir`, or package://pkg/rel, the file rel inside ROS package pkg
/// found by robot::findPackage over `package_path` (robot.yaml's, already made
/// absolute), then ROS_PACKAGE_PATH and AMENT_PREFIX_PATH/share.
/// @throws InputError naming the field: a malformed URI, a package not found (the
/// message lists every root searched), a file missing from the package.
std::filesystem::path resolveRobotFileField(const io::Reader& field, const std::filesystem::path& robot_file_dir,
                                            const std::vector<std::filesystem::path>& package_path);

}  // namespace regrip::grasps
