#pragma once
// The data of the viewer page, format regrip-view/1 (docs/viewer.md): the scene's
// meshes (the collision checker's own), the problem's start and goal, the roadmap
// from a store, an object path from `regrip plan object --json` or a whole plan
// (regrip-plan/2, with every robot link's pose by FK at each point), as one JSON
// object the page reads.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "regrip/core/configuration.hpp"
#include "regrip/core/metric.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/plan/plan.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app::viewer {

inline constexpr const char* kFormat = "regrip-view/1";

/// Playback speed of an object path on the page's timeline [metric units per
/// second]: waypoint i is reached at (metric length up to i) / kPathSpeed.
inline constexpr double kPathSpeed = 0.05;

/// An object path as `regrip plan object --json` writes it.
struct ObjectPath {
  std::filesystem::path file;
  std::string status;   ///< "" when the file has none
  std::string problem;  ///< "" when the file has none
  std::vector<Configuration> waypoints;
};

/// Reads the `path` of a `regrip plan object --json` file (other fields are
/// optional: `status`, `problem`).
/// @throws InputError naming the file and the field (e.g. "path[3].q") when the file
/// is missing, is not JSON, or a waypoint is malformed (not 3 + 4 finite numbers, a
/// quaternion far from unit norm).
ObjectPath readObjectPath(const std::filesystem::path& file);

/// Reads `--joints` items into the robot's joint vector, starting from its default
/// (every arm at its home from groups.yaml, other joints at 0 or their nearer
/// limit). Each item is `ARM=q1,q2,...` (an arm's chain joints, base to tip) or
/// `JOINT=value` (one URDF joint by name, [rad] or [m]).
/// @throws InputError (field "--joints") for an unknown arm or joint, a wrong count,
/// a value that is not a finite number or outside the joint's limits.
Eigen::VectorXd parseJoints(const robot::RobotModel& model, const std::vector<std::string>& items);

struct ViewInputs {
  scene::Puzzle puzzle;
  std::optional<std::string> problem;          ///< problem name
  std::optional<std::filesystem::path> store;  ///< roadmap store
  std::optional<ObjectPath> path;
  /// A whole two-arm plan (`regrip view --plan`, docs/viewer.md "plan"): needs the
  /// robot (`robot`, `show_robot`); its link poses are computed here by FK at every
  /// point. `plan_file` names the file in errors and in the data.
  std::optional<plan::Plan> plan;
  std::filesystem::path plan_file;
  /// The puzzle's robot (robot.yaml): names the arms and grasps of the store's
  /// zones; its bodies are drawn when `show_robot`.
  std::optional<grasps::PuzzleRobot> robot;
  bool show_robot = false;
  Eigen::VectorXd joints;  ///< the robot's joint vector; empty: the default (arms at home)
  /// "ARM/GRASP" (names): the zone the page colours the roadmap by at load; empty:
  /// vertex cost. @throws InputError from buildViewData when it names no zone there.
  std::string zone;
  /// What the page's camera frames at load: "scene" (scene and path) or "all" (also
  /// the roadmap and the robot); "roadmap": scene, path and roadmap.
  std::string frame = "scene";
  int vertex = -1;  ///< roadmap vertex the page chooses at load; -1: none. @throws InputError when out of range
};

/// Builds the page data. @throws InputError for an unknown problem, a store that
/// is missing, not a store, or built for another scene, zones that do not fit the
/// robot's arms or grasp set, or a `zone` that names no arm / grasp; a plan for another
/// robot or joint list than the puzzle's (named by `plan_file`).
nlohmann::json buildViewData(const ViewInputs& in);

}  // namespace regrip::app::viewer
