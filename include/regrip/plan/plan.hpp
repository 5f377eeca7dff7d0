#pragma once
// The plan (docs/architecture.md, "Layers": plan; docs/formats.md, "Plan"): a timed
// trajectory of every actuated joint of the robot (both arms and grippers), after
// trajectory_msgs/JointTrajectory (`joint_names`, `points` with `positions` and
// `time_from_start`), with the object's pose and who holds it (which arms, with
// which grasp) at every point, labelled segments, and a summary of how it was found
// (paper Table I's stage times and counts). It is self-contained: it names the
// problem and puzzle it solves and carries the identity of what it was made with --
// the robot (its description's hash, where it stands, the robot file), every grasp
// it uses (transform and openings) and the grasp set's hash -- so that `plan
// validate` and `view` can refuse a plan made for another placement, robot, grasp set
// or problem and say which option to pass (identity.hpp).
//
// One JSON file, format regrip-plan/2, written atomically (a temporary file in the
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

inline constexpr const char* kPlanFormat = "regrip-plan/2";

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
  /// The joints' velocities at this point, as JointTrajectory's `velocities` [rad/s or
  /// m/s]; between two points the motion is the cubic Hermite curve of positions and
  /// velocities (what a ROS trajectory controller runs), along the straight segment
  /// when both velocities point along it. Empty in a file: at rest.
  Eigen::VectorXd velocities;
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

/// Which puzzle the plan is for: the validator refuses a plan for another scene, or
/// for its problem as it was before its start, goal or obstacles changed.
struct PuzzleIdentity {
  std::string scene;          ///< Scene::name
  std::string geometry_hash;  ///< Scene::geometryHash()
  std::string problem_hash;   ///< scene::problemHash of the plan's problem
  bool operator==(const PuzzleIdentity&) const = default;
};

/// Which robot the plan moves and where it stands.
struct RobotIdentity {
  std::string name;              ///< RobotModel::name()
  std::string description_hash;  ///< robot::descriptionHash(): URDF, meshes, groups file, SRDF
  Configuration base_pose;       ///< X_WR: the robot's root link in the world (the robot file's base_pose)
  /// The robot file as it was given (`solve --robot`, or the puzzle's robot.yaml):
  /// informational, named in the messages that say which --robot to pass, never compared.
  std::string robot_file;
  bool operator==(const RobotIdentity& o) const;
};

/// One grasp the plan uses, as the grasp set gave it for one arm: what the plan
/// holds the object with, so the plan can be checked (and drawn) against the set
/// it was made with.
struct PlanGrasp {
  std::string arm;               ///< the arm's name (groups file)
  std::string id;                ///< the grasp's id (grasp set)
  Configuration X_OT;            ///< grasp_pose: the tool frame in the object's frame
  double opening = 0;            ///< grasp_posture: the closed finger opening [m]
  double pre_grasp_opening = 0;  ///< pre_grasp_posture: the opening while approaching [m]
  bool operator==(const PlanGrasp& o) const;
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
  RobotIdentity robot;
  /// The grasps the plan uses, each (arm, id) once: every point's `holding` names
  /// one of them (solve writes exactly those, in the order of first use).
  std::vector<PlanGrasp> grasps;
  std::string grasp_set_hash;  ///< GraspSet::hash() of the set the grasps are from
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
/// The identity parts of a plan file, as toJson(Plan) writes them (docs/formats.md, "Plan").
nlohmann::json toJson(const PuzzleIdentity& puzzle);
nlohmann::json toJson(const RobotIdentity& robot);
nlohmann::json toJson(const PlanGrasp& grasp);
/// @throws InputError(file, field) for a wrong or missing `format` (regrip-plan/1
/// too: it lacks the robot's placement and the grasps; solve again), a missing
/// field, a wrong type, a non-finite number, a positions list of the wrong length,
/// time stamps that decrease, a segment outside the points, an unknown label, a
/// point holding a grasp that is not in `grasps`, a grasp listed twice.
Plan planFromJson(const nlohmann::json& j, const std::string& file = "");

/// Writes the plan atomically (temporary file + rename).
/// @throws InputError when the file cannot be written.
void writePlan(const Plan& plan, const std::filesystem::path& file);
/// @throws InputError for a missing, unreadable, truncated or malformed file.
Plan readPlan(const std::filesystem::path& file);

/// Time parametrization of a joint-space polyline (docs/formats.md, "Timing"): the
/// polyline is cut into runs of collinear segments (the robot stops where the
/// direction changes: a corner, or a joint that starts or stops); along a run every
/// joint moves in sync, accelerating and braking within every joint's velocity and
/// acceleration limit (a trapezoidal speed profile sampled at the points, constant
/// acceleration between two points).
struct TimingParams {
  /// A segment where nothing moves (a pause) takes this long [s], so time stamps
  /// strictly increase.
  double min_segment_s = 0.01;
  /// Fractions of the model's velocity and acceleration limits used, in (0, 1].
  double velocity_scale = 1.0, acceleration_scale = 1.0;
  /// Two consecutive segments are collinear (no stop between them) when their
  /// directions' cosine is at least 1 - this.
  double collinear_tolerance = 1e-12;
  /// @throws std::logic_error on a non-positive or non-finite value, or a scale above 1.
  void validate() const;
};

/// Time stamps and velocities of a joint-space polyline.
struct Timing {
  std::vector<double> time;                ///< [s], the first t0
  std::vector<Eigen::VectorXd> velocity;   ///< per waypoint, in the model's variable order
};

/// Times `waypoints` (full joint vectors in the model's variable order) from rest at
/// t0 to rest, with the model's limits (robot::Joint::velocity, acceleration; mimic
/// joints included). A run of one segment follows the smooth step (a cubic from rest
/// to rest); a longer run takes at each point the highest speed from which it can
/// still accelerate from its start and brake to its end.
/// @throws std::logic_error when a waypoint has the wrong size.
Timing timeTrajectory(const robot::RobotModel& model, const std::vector<Eigen::VectorXd>& waypoints,
                      const TimingParams& params = {}, double t0 = 0);

/// The effective limits of each variable: the smallest over the joints it drives
/// (itself and its mimics, divided by |multiplier|) [per second, per second^2].
struct VariableLimits {
  std::vector<double> velocity, acceleration;
};
VariableLimits variableLimits(const robot::RobotModel& model);

}  // namespace regrip::plan
