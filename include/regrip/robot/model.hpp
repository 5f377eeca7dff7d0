#pragma once
// The robot model: a kinematic tree read from URDF (urdfdom), its collision
// bodies, and its arms as named in a groups file (docs/robot.md). Immutable once
// loaded and shared read-only as shared_ptr<const RobotModel>; everything a query
// changes lives in a Workspace (workspace.hpp), one per thread (docs/architecture.md, "Conventions").
//
// The joint vector ("variables") holds one value per actuated URDF joint
// (revolute, continuous, prismatic) that is not a mimic joint, in URDF order of
// a depth-first walk from the root. Joints held at a value (groups file
// `held_joints`) are not variables: they are folded into a fixed joint at load.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "regrip/core/configuration.hpp"
#include "regrip/core/hash.hpp"
#include "regrip/geometry/mesh.hpp"
#include "regrip/robot/kinematics.hpp"
#include "regrip/robot/mesh_collision.hpp"

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace regrip::robot {

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent = -1;                                  ///< parent link index
  int child = -1;                                   ///< child link index
  Configuration X_PJ;                               ///< joint frame in the parent link's frame (URDF origin)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit, in the joint frame
  /// The bounds every query uses [rad] or [m]; continuous: -inf, +inf. The URDF's
  /// <limit>, narrowed to its <safety_controller> soft limits when
  /// LoadOptions::soft_limits (docs/robot.md, "Joint limits").
  double lower = 0, upper = 0;
  /// Speed limit from URDF <limit velocity=...> [rad/s] or [m/s]; +inf when the joint
  /// has no <limit> element (a continuous joint may omit it) or is fixed.
  double velocity = std::numeric_limits<double>::infinity();
  /// Acceleration limit [rad/s^2] or [m/s^2]: a joint_limits.yaml's max_acceleration
  /// (URDF has none). After load, every moving joint has finite velocity and
  /// acceleration limits: where no file gives one, LoadOptions' defaults
  /// (RobotModel::defaultedLimits names those a plan moves; docs/robot.md, "Joint limits").
  double acceleration = std::numeric_limits<double>::infinity();
  int variable = -1;                              ///< index in the joint vector; -1 when fixed or mimic
  int mimic = -1;                                 ///< variable this joint mimics, or -1
  double mimic_multiplier = 1, mimic_offset = 0;  ///< value = multiplier * q[mimic] + offset
  /// Held at held_value (groups file `held_joints`, or a mimic of a held joint): the
  /// motion is folded into X_PJ and the joint is kFixed; held_type is its URDF type.
  bool held = false;
  double held_value = 0;
  JointType held_type = JointType::kFixed;
};

/// One URDF <collision> element: a primitive or a mesh, in its link's frame.
struct CollisionPrimitive {
  enum class Kind { kBox, kSphere, kCylinder, kMesh };
  Kind kind = Kind::kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< full sides, for kBox
  double radius = 0, length = 0;                       ///< kSphere, kCylinder (along local z)
  Configuration X_LG;                                  ///< geometry in the link frame
  std::shared_ptr<const fcl::CollisionGeometry<double>> fcl;
  std::shared_ptr<const geometry::Mesh> mesh;  ///< triangles in the geometry frame (viewer, exports)
  /// kMesh checked as its convex hull (LoadOptions::mesh_collision): the hull, else null.
  std::shared_ptr<const geometry::Mesh> hull;
  /// How far the hull's surface may stand off the mesh [m] (mesh_collision.hpp,
  /// hullDeviation): collisions up to this far from the mesh may be reported. 0 without a hull.
  double hull_deviation = 0;
  /// A solid containing `fcl`, tested first where it is cheaper (the hull of a mesh checked
  /// as triangles, MeshCollisionGeometry::bound), else null.
  std::shared_ptr<const fcl::CollisionGeometry<double>> bound;
};

struct Link {
  std::string name;
  int parent_joint = -1;  ///< -1 for the root
  std::vector<CollisionPrimitive> collision;
  /// A sphere in the link frame containing all collision geometry (broad phase).
  Eigen::Vector3d sphere_center = Eigen::Vector3d::Zero();
  double sphere_radius = 0;
  bool hasCollision() const { return !collision.empty(); }
};

/// An arm as named in the groups file or the SRDF: the chain from base_link to
/// tip_link (its tool frame), its parallel-jaw gripper and its home configuration.
struct Arm {
  std::string name;
  std::string srdf_group;    ///< the SRDF chain group it comes from (empty: the groups file alone)
  std::string end_effector;  ///< the SRDF end effector on it (empty when none)
  int base_link = -1, tip_link = -1;
  KinematicChain chain;
  std::vector<int> variables;      ///< joint-vector index of each chain joint, base to tip
  std::vector<int> moved_links;    ///< links whose pose depends on the chain's joints
  int gripper_variable = -1;       ///< joint-vector index of the gripper joint, or -1
  double joint_per_opening = 0.5;  ///< gripper joint value per metre of finger opening
  double max_opening = 0;          ///< [m]
  std::vector<int> touch_links;    ///< links allowed to touch the object this arm holds
  ArmVector home = ArmVector::Zero();
};

/// Where a link pair is never checked, and why (docs/robot.md).
struct AllowedCollision {
  int a, b;  ///< link indices, a < b
  /// MoveIt's "Adjacent", "Default", "Always", "Never" when derived
  /// (allowed_collisions.hpp); the SRDF's or the groups file's reason otherwise.
  std::string reason;
};

/// The fewest samples accepted for the "Never" pass (MoveIt's setup assistant offers
/// 1,000 to 100,000 and defaults to 10,000): fewer would disable pairs that merely
/// were not seen colliding in a handful of configurations.
constexpr int kMinNeverSamples = 1000;

/// How the allowed-collision list is derived when no SRDF gives it, as MoveIt's
/// setup assistant does (allowed_collisions.hpp; docs/robot.md, "Allowed collisions").
struct AclParams {
  /// Random configurations for "Always": a pair colliding in at least
  /// always_fraction of them is disabled (MoveIt: 200 and 0.95). 0: no pass.
  int always_samples = 200;
  double always_fraction = 0.95;
  /// Disable the pairs colliding at MoveIt's default configuration (every joint at
  /// 0, or mid-range when 0 is outside its limits), as MoveIt does ("Default").
  bool default_state = true;
  /// Random configurations for "Never": pairs not seen colliding in any of them are
  /// disabled. 0: no pass (the default when loading); else >= kMinNeverSamples.
  /// Sampling cannot prove a pair never collides: a "Never" pair colliding in an
  /// unsampled configuration goes unnoticed (docs/robot.md).
  int never_samples = 0;
  std::uint64_t seed = 1;  ///< every sample is drawn from Rng(seed): same seed, same list

  /// @throws InputError(field "samples") for never_samples in (0, kMinNeverSamples).
  void validate() const;
};

struct LoadOptions {
  /// Directories that hold ROS packages, searched before the environment's:
  /// package://pkg/f is <package pkg>/f, the package found by its package.xml
  /// <name> or its folder's name anywhere below a directory (robot/ros_packages.hpp).
  /// An ancestor directory of the URDF that is package pkg is tried last.
  std::vector<std::filesystem::path> package_path;
  /// Also search ROS_PACKAGE_PATH and AMENT_PREFIX_PATH/share (after package_path).
  bool use_environment = true;
  /// An SRDF (robot/srdf.hpp): its chain groups with end effectors are arms, its
  /// disable_collisions the allowed-collision list (no derivation then); the groups
  /// file adds grippers, homes, held joints and pairs (docs/robot.md, "SRDF").
  std::filesystem::path srdf;
  /// The SRDF group_state that is each arm's home (robot.yaml `home_state`): MoveIt
  /// configs name it "home", "ready", ... A state of the arm's group, or of a group
  /// holding it ("arms"), with a value for every chain joint (docs/robot.md, "SRDF").
  std::string home_state = "home";
  /// Joint bounds: the URDF <limit> narrowed to its <safety_controller>
  /// soft_lower_limit / soft_upper_limit where given (as MoveIt and TRAC-IK), or
  /// the <limit> alone when false (docs/robot.md, "Joint limits").
  bool soft_limits = true;
  /// The derivation of the allowed-collision list without an SRDF.
  AclParams acl = {};
  /// Refuse a model whose home configuration is in self-collision (every colliding
  /// pair named in one InputError). `regrip robot setup` turns it off to report them.
  bool check_home = true;
  /// A MoveIt-style joint_limits.yaml (`joint_limits: {NAME: {has_velocity_limits,
  /// max_velocity, has_acceleration_limits, max_acceleration}}`): its limits override
  /// the URDF's (docs/robot.md, "Joint limits"). Empty: none.
  std::filesystem::path joint_limits_file;
  /// Limits of a moving joint that neither the URDF nor joint_limits_file gives
  /// [rad/s or m/s; rad/s^2 or m/s^2].
  double default_velocity = 1.0, default_acceleration = 2.0;
  /// How <collision><mesh> elements are checked (docs/robot.md, "Mesh collision"): per mesh,
  /// its convex hull where that stays within kAutoHullDeviation of it, else its triangles
  /// (the default); or every mesh by its hull, or by its triangles.
  MeshCollision mesh_collision = MeshCollision::kAuto;
};

class RobotModel {
 public:
  /// Loads the URDF, (unless `groups` is empty) the groups file and (unless
  /// options.srdf is empty) the SRDF.
  /// @throws InputError naming the file and the field for anything malformed:
  /// unparsable XML, a joint type we do not support, a missing mesh, an unknown
  /// link or joint in the groups file or SRDF, an arm with more than kMaxArmDof
  /// joints, an actuated joint that is not held between the root and an arm's base,
  /// link pairs colliding at home (all of them, field "home").
  static std::shared_ptr<const RobotModel> load(const std::filesystem::path& urdf,
                                                const std::filesystem::path& groups = {},
                                                const LoadOptions& options = {});

  const std::string& name() const { return name_; }
  const std::filesystem::path& urdfFile() const { return urdf_file_; }
  /// The groups file it was loaded with (empty when none).
  const std::filesystem::path& groupsFile() const { return groups_file_; }
  /// The SRDF it was loaded with (empty when none).
  const std::filesystem::path& srdfFile() const { return srdf_file_; }
  const std::filesystem::path& jointLimitsFile() const { return joint_limits_file_; }
  /// The moving joints whose velocity / acceleration limit is LoadOptions' default
  /// because no file gives one, in joint order (reported at load by the CLI).
  struct DefaultedLimits {
    std::vector<std::string> velocity, acceleration;
    double default_velocity = 0, default_acceleration = 0;
  };
  const DefaultedLimits& defaultedLimits() const { return defaulted_; }
  /// Every mesh file the URDF's collision elements name, resolved, in URDF order
  /// (each once): with the URDF and the groups file, all the robot's input files.
  const std::vector<std::filesystem::path>& meshFiles() const { return mesh_files_; }
  /// The LoadOptions::mesh_collision it was loaded with.
  MeshCollision meshCollision() const { return mesh_collision_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  /// Joints in an order where every parent link comes before its children.
  const std::vector<int>& jointOrder() const { return joint_order_; }
  int rootLink() const { return root_; }
  int linkIndex(const std::string& name) const;   ///< -1 when unknown
  int jointIndex(const std::string& name) const;  ///< -1 when unknown

  int variableCount() const { return int(variable_joints_.size()); }
  const Joint& variableJoint(int v) const { return joints_[variable_joints_[v]]; }
  /// Zero where 0 is within the limits, else the nearer limit; arms at their home
  /// (held joints are not variables: they stay at their value).
  Eigen::VectorXd defaultVariables() const;

  const std::vector<Arm>& arms() const { return arms_; }
  const Arm& arm(int i) const { return arms_.at(i); }
  int armIndex(const std::string& name) const;  ///< -1 when unknown

  /// Link pairs (a < b, both with collision geometry) that self-collision checks.
  const std::vector<std::pair<int, int>>& selfCollisionPairs() const { return self_pairs_; }
  const std::vector<AllowedCollision>& allowedCollisions() const { return allowed_; }
  bool isAllowed(int a, int b) const;

  /// Pose of link `link` in the root frame when every variable is `q`.
  Configuration linkPose(const Eigen::VectorXd& q, int link) const;

 private:
  RobotModel() = default;
  friend class ModelBuilder;

  std::string name_;
  std::filesystem::path urdf_file_, groups_file_, srdf_file_, joint_limits_file_;
  DefaultedLimits defaulted_;
  std::vector<std::filesystem::path> mesh_files_;
  MeshCollision mesh_collision_ = MeshCollision::kAuto;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> joint_order_;
  std::vector<int> variable_joints_;
  int root_ = 0;
  std::vector<Arm> arms_;
  std::vector<std::pair<int, int>> self_pairs_;
  std::vector<AllowedCollision> allowed_;
  std::set<std::pair<int, int>> allowed_set_;
};

/// The links rigidly attached to arm `arm`'s tool frame when its joints move (the
/// child link of the chain's last joint and every link below it: palm, fingers),
/// those with collision geometry, in index order. Empty for an arm without joints.
std::vector<int> gripperLinks(const RobotModel& model, int arm);

/// The robot's description in `h`: its URDF, every mesh file the URDF names, the
/// groups file and the SRDF when it was loaded with one (Fnv1a::addFile each, in
/// that order) -- what the robot is, not where it stands. The zone inputs hash
/// covers it (grasps::zoneInputsHash); a plan records it (plan::RobotIdentity), so
/// a plan for another description of the robot is refused.
void addDescription(Fnv1a& h, const RobotModel& model);
/// addDescription alone: 16 hex digits.
std::string descriptionHash(const RobotModel& model);

}  // namespace regrip::robot
