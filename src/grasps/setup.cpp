#include "regrip/grasps/setup.hpp"

#include <cstdlib>

#include "regrip/core/error.hpp"
#include "regrip/io/yaml_reader.hpp"
#include "regrip/robot/mesh_collision.hpp"
#include "regrip/robot/ros_packages.hpp"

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

std::vector<fs::path> robotSearchPath(const fs::path& robot_file_dir) {
  std::vector<fs::path> dirs{robot_file_dir / ".." / ".." / "robots"};
  if (const char* env = std::getenv("REGRIP_ROBOT_PATH")) {
    std::string rest = env;
    for (std::size_t at = 0; at <= rest.size();) {
      const std::size_t colon = std::min(rest.find(':', at), rest.size());
      if (colon > at) dirs.emplace_back(rest.substr(at, colon - at));
      at = colon + 1;
    }
  }
  dirs.push_back(bundledRobotsDir());
  return dirs;
}

fs::path puzzleRobotFile(const scene::Puzzle& puzzle, const fs::path& robot_file) {
  return robot_file.empty() ? puzzle.dir / "robot.yaml" : robot_file;
}

namespace {

std::string joined(const std::vector<fs::path>& dirs) {
  std::string s;
  for (const auto& d : dirs) s += (s.empty() ? "" : ", ") + d.string();
  return s;
}

/// The robot directory <dir>/<name>/ holding <name>.urdf, from the first entry of
/// the search path that has one.
fs::path findRobotDir(const Reader& robot_field, const std::string& name, const fs::path& robot_file_dir) {
  const auto dirs = robotSearchPath(robot_file_dir);
  for (const auto& d : dirs)
    if (fs::is_regular_file(d / name / (name + ".urdf"))) return d / name;
  robot_field.fail("robot '" + name + "' not found: no " + name + "/" + name + ".urdf in [" + joined(dirs) +
                   "] (the robot file's ../../robots, REGRIP_ROBOT_PATH, the bundled robots; or give urdf: as a "
                   "path or package://)");
}

}  // namespace

fs::path resolveRobotFileField(const Reader& field, const fs::path& robot_file_dir,
                               const std::vector<fs::path>& package_path) {
  const std::string value = field.string();
  const std::string prefix = "package://";
  if (value.rfind(prefix, 0) != 0) return robot_file_dir / value;
  const std::string rest = value.substr(prefix.size());
  const auto slash = rest.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size())
    field.fail("malformed package URI '" + value + "' (package://<package>/<path in it>)");
  const std::string pkg = rest.substr(0, slash);
  std::vector<fs::path> roots = package_path;
  const auto env = robot::packagePathFromEnvironment();
  roots.insert(roots.end(), env.begin(), env.end());
  const auto dir = robot::findPackage(pkg, roots);
  if (!dir)
    field.fail("package '" + pkg + "' (by package.xml <name> or folder name) not found in [" + joined(roots) +
               "] (--package-path, the robot file's package_path, ROS_PACKAGE_PATH, AMENT_PREFIX_PATH/share)");
  const fs::path file = *dir / rest.substr(slash + 1);
  if (!fs::exists(file))
    field.fail("package '" + pkg + "' is " + dir->string() + ", which has no " + rest.substr(slash + 1));
  return file;
}

// The files and load options a robot file names (docs/robot.md, "Finding the
// robot"): urdf:, groups: and srdf: are paths relative to the robot file's
// directory or package:// URIs; without urdf: the robot is <name>/ on the robot
// search path, its groups file beside its URDF. `package_path` (--package-path)
// comes before the file's own package_path.
namespace {
RobotFiles robotFilesOf(const Reader& top, const fs::path& file, const std::vector<fs::path>& package_path) {
  top.onlyKeys(
      {"format", "robot", "urdf", "groups", "srdf", "joint_limits", "joint_limits_file", "package_path", "mesh_collision",
       "grasps", "home_state", "base_pose"});
  const std::string f = top["format"].string();
  if (f != kRobotFormat)
    top["format"].fail("unsupported format '" + f + "' (this regrip reads '" + kRobotFormat + "')");
  RobotFiles rf;
  rf.robot = top["robot"].string();
  const fs::path dir = file.parent_path();
  rf.options.package_path = package_path;
  if (top.has("package_path")) {
    const Reader pp = top["package_path"];
    for (std::size_t i = 0; i < pp.size(); ++i) rf.options.package_path.push_back(dir / pp[i].string());
  }
  const auto& roots = rf.options.package_path;
  const fs::path robot_dir = top.has("urdf") ? fs::path() : findRobotDir(top["robot"], rf.robot, dir);
  rf.urdf = top.has("urdf") ? resolveRobotFileField(top["urdf"], dir, roots) : robot_dir / (rf.robot + ".urdf");
  rf.groups = top.has("groups") ? resolveRobotFileField(top["groups"], dir, roots)
              : top.has("urdf") ? rf.urdf.parent_path() / "groups.yaml"
                                : robot_dir / "groups.yaml";
  if (top.has("srdf")) rf.options.srdf = resolveRobotFileField(top["srdf"], dir, roots);
  // The SRDF group_state that is the arms' home (docs/robot.md, "SRDF").
  if (top.has("home_state")) {
    if (!top.has("srdf")) top["home_state"].fail("names an SRDF group_state, but the robot file names no srdf");
    rf.options.home_state = top["home_state"].string();
  }
  // The grasp set this robot's gripper uses on the puzzle's object (docs/robot.md,
  // "robot.yaml"); default: the puzzle's grasps.yaml.
  if (top.has("grasps")) {
    rf.grasps = resolveRobotFileField(top["grasps"], dir, roots);
    if (!fs::is_regular_file(rf.grasps)) top["grasps"].fail("no grasp set at " + rf.grasps.string());
  }
  // MoveIt's joint_limits.yaml (docs/robot.md, "Joint limits"): named, or found beside
  // the groups file as MoveIt's config packages keep it.
  if (top.has("joint_limits_file"))
    rf.options.joint_limits_file = resolveRobotFileField(top["joint_limits_file"], dir, roots);
  else if (const fs::path beside = rf.groups.parent_path() / "joint_limits.yaml"; fs::exists(beside))
    rf.options.joint_limits_file = beside;
  if (top.has("joint_limits")) {
    const std::string l = top["joint_limits"].string();
    if (l != "soft" && l != "hard") top["joint_limits"].fail("must be 'soft' or 'hard', not '" + l + "'");
    rf.options.soft_limits = l == "soft";
  }
  if (top.has("mesh_collision")) {  // docs/robot.md, "Mesh collision"
    const auto mode = robot::parseMeshCollision(top["mesh_collision"].string());
    if (!mode) top["mesh_collision"].fail("must be 'auto', 'hull' or 'mesh'");
    rf.options.mesh_collision = *mode;
  }
  return rf;
}
}  // namespace

RobotFiles readRobotFiles(const fs::path& robot_file, const std::vector<fs::path>& package_path) {
  return robotFilesOf(Reader::loadFile(robot_file.string()), robot_file, package_path);
}

PuzzleRobot loadPuzzleRobot(const scene::Puzzle& puzzle, const fs::path& robot_file,
                            const std::vector<fs::path>& package_path, PuzzleGrasps grasps) {
  PuzzleRobot pr;
  pr.file = puzzleRobotFile(puzzle, robot_file);
  const Reader top = Reader::loadFile(pr.file.string());
  const RobotFiles rf = robotFilesOf(top, pr.file, package_path);
  const std::string& name = rf.robot;
  // scene.yaml's robot is the puzzle's default, the one its own robot.yaml must name;
  // a robot file given with --robot may bring any robot (docs/robot.md, "Placements").
  if (robot_file.empty() && !puzzle.scene.robot.empty() && puzzle.scene.robot != name)
    top["robot"].fail("names robot '" + name + "' but " + puzzle.scene.file.string() + " is for robot '" +
                      puzzle.scene.robot + "'");
  pr.model = robot::RobotModel::load(rf.urdf, rf.groups, rf.options);
  if (pr.model->name() != name)
    top["robot"].fail("names robot '" + name + "' but " + rf.urdf.string() + " is robot '" + pr.model->name() + "'");
  pr.X_WR = top["base_pose"].pose();
  pr.default_grasps = rf.grasps.empty() ? puzzle.dir / "grasps.yaml" : rf.grasps;
  if (grasps == PuzzleGrasps::kLoad) useGraspSet(pr, puzzle, pr.default_grasps);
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
