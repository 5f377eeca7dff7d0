#pragma once
// Grasp sets (paper section III-B: "a grasp defines a rigid body transformation
// which relates the pose of the movable object to the pose of the gripper ... and
// the values for the gripper joint coordinates"). The YAML format (docs/robot.md)
// names its fields after MoveIt's moveit_msgs/Grasp where they fit: id, grasp_pose,
// grasp_posture, pre_grasp_posture, pre_grasp_approach, post_grasp_retreat,
// grasp_quality.
#include <filesystem>
#include <string>
#include <vector>

#include "regrip/core/configuration.hpp"
#include "regrip/robot/model.hpp"

namespace regrip::grasps {

/// moveit_msgs/GripperTranslation: a straight motion of the tool before grasping or
/// after releasing.
struct GripperTranslation {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< unit, in the tool frame
  double desired_distance = 0;                           ///< [m]
  double min_distance = 0;                               ///< [m]
};

struct Grasp {
  std::string id;
  std::vector<std::string> arms;  ///< arm names it is for; empty: every arm
  Configuration grasp_pose;       ///< X_OT: the tool frame in the object's frame
  double opening = 0;             ///< grasp_posture: finger opening on the object [m]
  double pre_grasp_opening = 0;   ///< pre_grasp_posture: finger opening while approaching [m]
  GripperTranslation pre_grasp_approach, post_grasp_retreat;
  double quality = 1.0;  ///< grasp_quality, for reports only

  bool forArm(const std::string& arm) const;
};

/// How closely a grasp's fingertips (its arm's touch_links) must meet the object at
/// the grasp's opening (the touch check, grasps/touch.hpp; docs/robot.md, "The
/// touch check"). grasps.yaml's optional `touch: {max_gap, max_depth}`.
struct TouchTolerance {
  /// Largest separation of a fingertip from the object [m]. A gripper closes until
  /// its fingers meet the object, so a gap is how far the real grasp differs from
  /// the modelled one: half a millimetre is a third of the ring's 1.5 mm clearance
  /// in the card's holes (the scene's motion_resolution is that third too), and
  /// six times the 0.08 mm by which the 16-sided tube's flats lie inside its circle.
  double max_gap = 0.0005;
  /// Deepest a fingertip may sink into the object [m]: how far it must move as the
  /// gripper opens to be clear. A flat 20 mm finger pad on the ring's inner surface
  /// (the side grasps, radius 46 mm) sinks at its corners by the sagitta
  /// 46 - sqrt(46^2 - 10^2) = 1.1 mm; 1.5 mm admits that, and refuses a finger
  /// deeper than the ring's clearance in the holes.
  double max_depth = 0.0015;
  /// @throws InputError (field "touch.max_gap" or "touch.max_depth") unless both are >= 0 and finite.
  void validate(const std::string& file = "") const;
  bool operator==(const TouchTolerance&) const = default;
};

struct GraspSet {
  std::filesystem::path file;
  std::string object;  ///< name of the object the set is for (the scene's movable object)
  std::vector<Grasp> grasps;
  TouchTolerance touch;  ///< not part of hash(): it decides whether a set loads, not its zones

  /// Indices of the grasps for `arm`, in file order.
  std::vector<int> forArm(const std::string& arm) const;
  /// Hash of everything that decides feasibility (poses, openings, arms): zones
  /// computed for one set are recomputed for another.
  std::string hash() const;
};

/// @throws InputError naming the file and the field on malformed input.
GraspSet loadGraspSet(const std::filesystem::path& file);

/// Writes `set` as regrip-grasps/1 (docs/robot.md), numbers with 17 significant
/// digits so that loadGraspSet reads the same poses back; `comment` lines (without
/// their "# ") head the file. Atomic: a temporary file next to it, then a rename.
/// @throws InputError (file) when it cannot be written.
void writeGraspSet(const GraspSet& set, const std::filesystem::path& file, const std::string& comment = "");

/// Checks the set against a robot: arm names exist, openings fit the grippers.
/// @throws InputError naming the grasp file and the field.
void validateGraspSet(const GraspSet& set, const robot::RobotModel& model);

}  // namespace regrip::grasps
