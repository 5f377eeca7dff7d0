#include "regrip/grasps/setup.hpp"

#include <cstdlib>

#include "regrip/core/error.hpp"
#include "regrip/io/yaml_reader.hpp"

namespace regrip::grasps {

namespace fs = std::filesystem;
using io::Reader;

namespace {
constexpr const char* kRobotFormat = "regrip-robot/1";
}

fs::path bundledRobotsDir() {
  if (const char* d = std::getenv("REGRIP_DATA_DIR")) return fs::path(d) / "robots";
  return fs::path(REGRIP_DATA_DIR) / "robots";
}

fs::path puzzleRobotFile(const scene::Puzzle& puzzle, const fs::path& robot_file) {
  return robot_file.empty() ? puzzle.dir / "robot.yaml" : robot_file;
}

namespace {

// The files and load options a robot file names. Paths are relative to the robot
// file's directory (the puzzle's for robot.yaml); without them the bundled robot
// directory data/robots/<robot>/ holds <robot>.urdf and groups.yaml.
RobotFiles robotFilesOf(const Reader& top, const fs::path& file) {
  top.onlyKeys({"format", "robot", "urdf", "groups", "srdf", "joint_limits", "package_path", "base_pose"});
  const std::string f = top["format"].string();
  if (f != kRobotFormat)
    top["format"].fail("unsupported format '" + f + "' (this regrip reads '" + kRobotFormat + "')");
  RobotFiles rf;
  rf.robot = top["robot"].string();
  const fs::path dir = file.parent_path();
  rf.urdf = top.has("urdf") ? dir / top["urdf"].string() : bundledRobotsDir() / rf.robot / (rf.robot + ".urdf");
  rf.groups = top.has("groups") ? dir / top["groups"].string() : bundledRobotsDir() / rf.robot / "groups.yaml";
  if (top.has("srdf")) rf.options.srdf = dir / top["srdf"].string();
  if (top.has("joint_limits")) {
    const std::string l = top["joint_limits"].string();
    if (l != "soft" && l != "hard") top["joint_limits"].fail("must be 'soft' or 'hard', not '" + l + "'");
    rf.options.soft_limits = l == "soft";
  }
  if (top.has("package_path")) {
    const Reader pp = top["package_path"];
    for (std::size_t i = 0; i < pp.size(); ++i) rf.options.package_path.push_back(dir / pp[i].string());
  }
  return rf;
}

}  // namespace

RobotFiles readRobotFiles(const fs::path& robot_file) {
  return robotFilesOf(Reader::loadFile(robot_file.string()), robot_file);
}

PuzzleRobot loadPuzzleRobot(const scene::Puzzle& puzzle, const fs::path& robot_file) {
  PuzzleRobot pr;
  pr.file = puzzleRobotFile(puzzle, robot_file);
  const Reader top = Reader::loadFile(pr.file.string());
  const RobotFiles rf = robotFilesOf(top, pr.file);
  const std::string& name = rf.robot;
  if (!puzzle.scene.robot.empty() && puzzle.scene.robot != name)
    top["robot"].fail("names robot '" + name + "' but " + puzzle.scene.file.string() + " is for robot '" +
                      puzzle.scene.robot + "'");
  pr.model = robot::RobotModel::load(rf.urdf, rf.groups, rf.options);
  if (pr.model->name() != name)
    top["robot"].fail("names robot '" + name + "' but " + rf.urdf.string() + " is robot '" + pr.model->name() + "'");
  pr.X_WR = top["base_pose"].pose();
  useGraspSet(pr, puzzle, puzzle.dir / "grasps.yaml");
  return pr;
}

void useGraspSet(PuzzleRobot& robot, const scene::Puzzle& puzzle, const std::filesystem::path& file) {
  GraspSet set = loadGraspSet(file);
  if (set.object != puzzle.scene.movable.name)
    throw InputError(set.file.string(), "object",
                     "is '" + set.object + "' but the scene's movable object is '" + puzzle.scene.movable.name + "'");
  validateGraspSet(set, *robot.model);
  robot.grasps = std::move(set);
}

}  // namespace regrip::grasps
