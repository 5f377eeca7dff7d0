#pragma once
// The plan (docs/architecture.md, "Layers": plan; docs/formats.md, "Plan"): a timed
// trajectory of every actuated joint of the robot (both arms and grippers), after
// trajectory_msgs/JointTrajectory (`joint_names`, `points` with `positions` and
// `time_from_start`), with the object's pose and who holds it (which arms, with
// which grasp) at every point, labelled segments, the problem and puzzle it solves,
// and a summary of how it was found (paper Table I's stage times and counts).
//
// One JSON file, format regrip-plan/1, written atomically (a temporary file in the
// same directory, then a rename: a crash never leaves half a plan) and read
// strictly: anything malformed is an InputError naming the file and the field.
#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "regrip/core/configuration.hpp"
#include "regrip/robot/model.hpp"

namespace regrip::plan {

inline constexpr const char* kPlanFormat = "regrip-plan/1";

/// What a stretch of the plan does (docs/architecture.md, "regrip solve").
enum class SegmentLabel { kTransit, kApproach, kGrasp, kTransfer, kHandoff, kRelease, kRetreat, kPark };
const char* toString(SegmentLabel label);
/// "transit", ...; std::nullopt for an unknown name.
std::optional<SegmentLabel> segmentLabelFromString(const std::string& name);

/// One arm holding the object with one grasp of the grasp set.
struct Hold {
  std::string arm;    ///< the arm's name (groups file)
  std::string grasp;  ///< the grasp's id (grasp set)
  bool operator==(const Hold&) const = default;
};

struct PlanPoint {
  Eigen::VectorXd positions;   ///< one value per Plan::joint_names [rad] or [m]
  double time_from_start = 0;  ///< [s], non-decreasing along the plan
  Configuration object;        ///< X_WO: the object's pose in the world (fixed object's frame)
  /// The arms that hold the object at this point (none, one, or both during a
  /// hand-off), in the robot's arm order.
  std::vector<Hold> holding;
  bool operator==(const PlanPoint& o) const;
};

struct Segment {
  SegmentLabel label = SegmentLabel::kTransit;
  std::string arm;          ///< the arm that acts in it
  int first = 0, last = 0;  ///< point indices, first <= last, inclusive
  bool operator==(const Segment&) const = default;
};

/// Which puzzle the plan is for: the validator refuses a plan for another scene.
struct PuzzleIdentity {
  std::string scene;          ///< Scene::name
  std::string geometry_hash;  ///< Scene::geometryHash()
  bool operator==(const PuzzleIdentity&) const = default;
};

/// How the plan was found (paper Table I). Times in seconds.
struct PlanSummary {
  std::string status = "solved";  ///< "solved", or why the search stopped
  double puzzle_plan_s = 0;       ///< object path(s): the lazy planner
  double grasp_selection_s = 0;   ///< the grasp-sequence search
  double plan_extraction_s = 0;   ///< arm motion planning for the chosen sequence
  int grasp_switches = 0;         ///< the first grasp included
  int object_paths_tried = 0;
  int dead_ends = 0;
  int grasps_tested = 0;
  bool operator==(const PlanSummary&) const = default;
};

struct Plan {
  std::string problem;  ///< the problem's name in the puzzle's problems file
  PuzzleIdentity puzzle;
  std::string robot;  ///< RobotModel::name()
  /// Every actuated, non-mimic joint of the robot, in the model's variable order.
  std::vector<std::string> joint_names;
  std::vector<PlanPoint> points;
  std::vector<Segment> segments;
  PlanSummary summary;
  bool operator==(const Plan& o) const;
};

/// The model's variable names, in variable order: what `joint_names` must be.
std::vector<std::string> jointNames(const robot::RobotModel& model);

nlohmann::json toJson(const Plan& plan);
/// @throws InputError(file, field) for a wrong or missing `format`, a missing field,
/// a wrong type, a non-finite number, a positions list of the wrong length, time
/// stamps that decrease, a segment outside the points, an unknown label.
Plan planFromJson(const nlohmann::json& j, const std::string& file = "");

/// Writes the plan atomically (temporary file + rename).
/// @throws InputError when the file cannot be written.
void writePlan(const Plan& plan, const std::filesystem::path& file);
/// @throws InputError for a missing, unreadable, truncated or malformed file.
Plan readPlan(const std::filesystem::path& file);

/// Time parametrization of a joint-space polyline (docs/formats.md, "Plan"): each
/// straight segment between consecutive waypoints is run at constant joint speed,
/// as fast as the slowest joint allows.
struct TimingParams {
  /// Every segment takes at least this long [s] (also when nothing moves: a grasp
  /// closing on the object, a pause), so time stamps strictly increase.
  double min_segment_s = 0.01;
  /// Fraction of the URDF velocity limits used, in (0, 1].
  double velocity_scale = 1.0;
  /// Speed used for joints whose URDF gives no velocity limit [rad/s or m/s].
  double default_velocity = 1.0;
  /// @throws std::logic_error on a non-positive or non-finite value, or a scale above 1.
  void validate() const;
};

/// Time stamps for `waypoints` (full joint vectors in the model's variable order),
/// the first at `t0`: segment k takes max(min_segment_s, max_j |dq_j| / (scale * v_j))
/// with v_j joint j's URDF velocity limit (default_velocity where there is none).
/// @throws std::logic_error when a waypoint has the wrong size.
std::vector<double> timeStamps(const robot::RobotModel& model, const std::vector<Eigen::VectorXd>& waypoints,
                               const TimingParams& params = {}, double t0 = 0);

}  // namespace regrip::plan
