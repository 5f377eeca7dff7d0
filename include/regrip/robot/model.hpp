#pragma once
// The robot model: a kinematic tree read from URDF (urdfdom), its collision
// bodies, and its arms as named in a groups file (docs/robot.md). Immutable once
// loaded and shared read-only as shared_ptr<const RobotModel>; everything a query
// changes lives in a Workspace (workspace.hpp), one per thread (docs/architecture.md, "Conventions").
//
// The joint vector ("variables") holds one value per actuated URDF joint
// (revolute, continuous, prismatic) that is not a mimic joint, in URDF order of
// a depth-first walk from the root.
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "regrip/core/configuration.hpp"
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
  double lower = 0, upper = 0;                      ///< [rad] or [m]; continuous: -inf, +inf
  /// Speed limit from URDF <limit velocity=...> [rad/s] or [m/s]; +inf when the joint
  /// has no <limit> element (a continuous joint may omit it) or is fixed.
  double velocity = std::numeric_limits<double>::infinity();
  int variable = -1;                              ///< index in the joint vector; -1 when fixed or mimic
  int mimic = -1;                                 ///< variable this joint mimics, or -1
  double mimic_multiplier = 1, mimic_offset = 0;  ///< value = multiplier * q[mimic] + offset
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

/// An arm as named in the groups file: the chain from base_link to tip_link (its
/// tool frame), its parallel-jaw gripper and its home configuration.
struct Arm {
  std::string name;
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
  int a, b;            ///< link indices, a < b
  std::string reason;  ///< "rigid", "adjacent", "always", or the groups file's reason
};

struct LoadOptions {
  /// Directories that hold ROS packages, searched before the environment's:
  /// package://pkg/f is <package pkg>/f, the package found by its package.xml
  /// <name> or its folder's name anywhere below a directory (robot/ros_packages.hpp).
  /// An ancestor directory of the URDF that is package pkg is tried last.
  std::vector<std::filesystem::path> package_path;
  /// Also search ROS_PACKAGE_PATH and AMENT_PREFIX_PATH/share (after package_path).
  bool use_environment = true;
  /// Random configurations sampled to find always-colliding link pairs.
  int acl_samples = 200;
  std::uint64_t acl_seed = 1;
  /// How <collision><mesh> elements are checked (docs/robot.md, "Mesh collision"): by their
  /// convex hulls (conservative, fast; the default) or by their triangles.
  MeshCollision mesh_collision = MeshCollision::kHull;
};

class RobotModel {
 public:
  /// Loads the URDF and (unless `groups` is empty) the groups file.
  /// @throws InputError naming the file and the field for anything malformed:
  /// unparsable XML, a joint type we do not support, a missing mesh, an unknown
  /// link or joint in the groups file, an arm with more than kMaxArmDof joints.
  static std::shared_ptr<const RobotModel> load(const std::filesystem::path& urdf,
                                                const std::filesystem::path& groups = {},
                                                const LoadOptions& options = {});

  const std::string& name() const { return name_; }
  const std::filesystem::path& urdfFile() const { return urdf_file_; }
  /// The groups file it was loaded with (empty when none).
  const std::filesystem::path& groupsFile() const { return groups_file_; }
  /// Every mesh file the URDF's collision elements name, resolved, in URDF order
  /// (each once): with the URDF and the groups file, all the robot's input files.
  const std::vector<std::filesystem::path>& meshFiles() const { return mesh_files_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  /// Joints in an order where every parent link comes before its children.
  const std::vector<int>& jointOrder() const { return joint_order_; }
  int rootLink() const { return root_; }
  int linkIndex(const std::string& name) const;   ///< -1 when unknown
  int jointIndex(const std::string& name) const;  ///< -1 when unknown

  int variableCount() const { return int(variable_joints_.size()); }
  const Joint& variableJoint(int v) const { return joints_[variable_joints_[v]]; }
  /// Zero where 0 is within the limits, else the nearer limit; arms at their home.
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
  std::filesystem::path urdf_file_, groups_file_;
  std::vector<std::filesystem::path> mesh_files_;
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

}  // namespace regrip::robot
