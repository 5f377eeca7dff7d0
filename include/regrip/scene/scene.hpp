#pragma once
// Scene and problem files (YAML; formats in docs/formats.md) and the puzzle
// bundle that pairs them. A scene holds the fixed object (and its stand), the
// movable object, the metric length L, the motion-check resolution and the
// workspace bounds of the movable object; a problem set holds named start/goal
// configurations, each with optional extra obstacles.
#include <filesystem>
#include <string>
#include <vector>

#include "regrip/collision/world.hpp"
#include "regrip/core/configuration.hpp"
#include "regrip/geometry/mesh.hpp"

namespace regrip::scene {

/// The metric length L the library's default lengths were tuned on: the
/// ring-and-card puzzle's (its ring's radius, 0.05 m). Every default length of the
/// planners is a multiple of the scene's L, written as its value here times
/// lengthScale(L), so that it is exactly the tuned value on the bundled puzzle
/// (docs/formats.md, "Lengths that scale with the scene").
inline constexpr double kReferenceMetricLength = 0.05;

/// L / kReferenceMetricLength: how much larger a scene is than the ring-and-card
/// puzzle (exactly 1 there; 1000 for that puzzle written in millimetres).
inline double lengthScale(double metric_length) { return metric_length / kReferenceMetricLength; }

enum class Role { kFixed, kObstacle, kMovable };
/// "fixed", "obstacle", "movable" (the scene file's words, docs/formats.md).
const char* toString(Role r);

struct SceneObject {
  std::string name;
  Role role = Role::kFixed;
  std::string shape_type;  ///< "box", "plate_with_holes", "torus_arc", "twisted_bar" or "mesh"
  geometry::Shape shape;
  Configuration pose;  ///< X_WB; ignored for the movable object
};

struct Scene {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::string robot;             ///< name of the robot the puzzle is meant for (later layers)
  double metric_length = 0;      ///< L of the metric [m]
  double motion_resolution = 0;  ///< motion-check step [metric units, m]
  Eigen::Vector3d workspace_min, workspace_max;
  std::vector<SceneObject> fixed;  ///< role fixed or obstacle
  SceneObject movable;

  /// The collision world of the scene alone (what the roadmap is built against).
  collision::CollisionWorld world() const;
  /// The world with extra obstacles added (a problem's, for instance).
  collision::CollisionWorld world(const std::vector<SceneObject>& extra) const;
  /// Only the given obstacles (and the workspace bounds): what can invalidate a
  /// roadmap that was validated against this scene's fixed objects when built.
  collision::CollisionWorld obstacleWorld(const std::vector<SceneObject>& obstacles) const;
  /// A hash of everything that decides validity: shapes, poses, L, resolution,
  /// workspace. A roadmap built for one scene is refused by another.
  std::string geometryHash() const;
};

struct Problem {
  std::string name;
  std::string description;
  Configuration start, goal;
  std::vector<SceneObject> obstacles;
};

struct ProblemSet {
  std::filesystem::path file;
  std::vector<Problem> problems;
  /// @throws InputError naming the problems file when `name` is unknown.
  const Problem& get(const std::string& name) const;
  std::size_t indexOf(const std::string& name) const;
  /// Every problem's name, in file order.
  std::vector<std::string> names() const;
};

/// A puzzle directory: scene.yaml and problems.yaml (and, in later layers,
/// queries.yaml and grasps.yaml).
struct Puzzle {
  std::filesystem::path dir;
  Scene scene;
  ProblemSet problems;
  collision::CollisionWorld worldFor(const Problem& problem) const { return scene.world(problem.obstacles); }
};

/// @throws InputError (file + field) on any malformed, missing or out-of-range input.
Scene loadScene(const std::filesystem::path& file);
ProblemSet loadProblems(const std::filesystem::path& file);
Puzzle loadPuzzle(const std::filesystem::path& dir);

/// A hash (16 hex digits) of what a problem asks: its start, its goal and its
/// obstacles (names, shapes, poses), not its name or description. A plan records
/// it (docs/formats.md, "Plan": `puzzle.problem_hash`), so a plan for a problem
/// since changed is refused.
std::string problemHash(const Problem& problem);

/// Throws InputError naming the problems file and the field when the problem's
/// start or goal is invalid (in collision, outside the workspace).
void validateProblem(const Puzzle& puzzle, const Problem& problem);

/// `mesh` moved so that the mean of its vertices is the origin: what scene.yaml's
/// `recenter: centroid` does to a mesh shape, as OMPL.app does to its robot mesh
/// (the mean over the vertices as read, identical vertices joined).
geometry::Mesh recenteredAtCentroid(geometry::Mesh mesh);

/// A bundled puzzle's directory, data/puzzles/<name> (REGRIP_DATA_DIR in the
/// environment overrides data/): the ring-and-card puzzle by default, or
/// "twisted_bar" (docs/puzzle.md).
std::filesystem::path bundledPuzzleDir(const std::string& name = "ring_card");

}  // namespace regrip::scene
