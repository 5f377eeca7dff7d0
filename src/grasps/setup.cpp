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

PuzzleRobot loadPuzzleRobot(const scene::Puzzle& puzzle, const fs::path& robot_file, PuzzleGrasps grasps) {
  PuzzleRobot pr;
  pr.file = puzzleRobotFile(puzzle, robot_file);
  const Reader top = Reader::loadFile(pr.file.string());
  top.onlyKeys({"format", "robot", "urdf", "groups", "package_path", "base_pose"});
  const std::string f = top["format"].string();
  if (f != kRobotFormat)
    top["format"].fail("unsupported format '" + f + "' (this regrip reads '" + kRobotFormat + "')");
  const std::string name = top["robot"].string();
  if (!puzzle.scene.robot.empty() && puzzle.scene.robot != name)
    top["robot"].fail("names robot '" + name + "' but " + puzzle.scene.file.string() + " is for robot '" +
                      puzzle.scene.robot + "'");
  // Paths are relative to the robot file's directory (the puzzle's for robot.yaml);
  // without them the bundled robot directory data/robots/<robot>/ holds <robot>.urdf
  // and groups.yaml.
  const fs::path dir = pr.file.parent_path();
  const fs::path urdf = top.has("urdf") ? dir / top["urdf"].string() : bundledRobotsDir() / name / (name + ".urdf");
  const fs::path groups = top.has("groups") ? dir / top["groups"].string() : bundledRobotsDir() / name / "groups.yaml";
  robot::LoadOptions opts;
  if (top.has("package_path")) {
    const Reader pp = top["package_path"];
    for (std::size_t i = 0; i < pp.size(); ++i) opts.package_path.push_back(dir / pp[i].string());
  }
  pr.model = robot::RobotModel::load(urdf, groups, opts);
  if (pr.model->name() != name)
    top["robot"].fail("names robot '" + name + "' but " + urdf.string() + " is robot '" + pr.model->name() + "'");
  pr.X_WR = top["base_pose"].pose();
  if (grasps == PuzzleGrasps::kLoad) useGraspSet(pr, puzzle, puzzle.dir / "grasps.yaml");
  return pr;
}

void useGraspSet(PuzzleRobot& robot, const scene::Puzzle& puzzle, const std::filesystem::path& file) {
  GraspSet set = loadGraspSet(file);
  if (set.object != puzzle.scene.movable.name)
    throw InputError(set.file.string(), "object",
                     "is '" + set.object + "' but the scene's movable object is '" + puzzle.scene.movable.name + "'");
  validateGraspSet(set, *robot.model);
  // The fingertips must touch the object at every grasp (docs/robot.md, "The touch check").
  TouchReport touch = checkTouch(set, *robot.model, puzzle.scene.movable.shape);
  requireTouch(touch, set, *robot.model);
  robot.grasps = std::move(set);
  robot.touch = std::move(touch);
}

}  // namespace regrip::grasps
