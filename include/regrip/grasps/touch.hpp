#pragma once
// The touch check: a grasp must hold its object (paper section III-B: a grasp
// "relates the pose of the movable object to the pose of the gripper ... and the
// values for the gripper joint coordinates"). With the gripper posed at the grasp
// (its tool frame at grasp_pose in the object's frame) and its fingers at the
// grasp's opening, every fingertip (the arm's touch_links) must touch the object's
// surface -- no farther from it than TouchTolerance::max_gap -- without sinking into
// it deeper than max_depth, and the gripper's other links (the palm) must be clear
// of it. A grasp set made for another object (a 5 cm ring's set on a 6 cm ring)
// fails it and is refused at load (docs/robot.md, "The touch check").
#include <string>
#include <vector>

#include "regrip/collision/world.hpp"
#include "regrip/grasps/grasp_set.hpp"
#include "regrip/robot/model.hpp"

namespace regrip::grasps {

/// One gripper link against the object at a grasp.
struct LinkTouch {
  int link = -1;
  bool fingertip = false;  ///< one of the arm's touch_links: must touch; else must be clear
  double gap = 0;          ///< separation from the object's surface [m]; 0 when touching or in it
  /// How deep it sank [m]: for a fingertip, how far it must move in its opening
  /// direction (as the gripper opens) to be clear of the object, found by bisection
  /// to 1 um on FCL's overlap test; for another link FCL's contact depth.
  double depth = 0;
  /// The link's geometry lies wholly inside the object (its centre inside, no surface
  /// crossed): sunk, whatever `gap` says; `gap` is then its distance to the surface,
  /// a lower bound of how deep it is.
  bool inside = false;
};

struct [[nodiscard]] GraspTouch {
  enum class Status {
    kTouching,   ///< every fingertip within tolerance, the rest clear
    kGap,        ///< a fingertip farther than max_gap from the object
    kSunk,       ///< a fingertip deeper than max_depth in the object, or inside it
    kCollision,  ///< a gripper link that is no fingertip overlaps the object
  };
  Status status = Status::kTouching;
  int arm = -1;
  std::vector<LinkTouch> links;  ///< the arm's gripper links (robot::gripperLinks), fingertips first
  double max_gap = 0;            ///< the largest fingertip gap [m]
  double max_depth = 0;          ///< the deepest fingertip [m] (for one inside: its distance to the surface)
  bool ok() const { return status == Status::kTouching; }
  /// What failed, with the link and the measure in mm ("l_gripper_l_finger_link is 5.0 mm
  /// from the object (at most 0.5 mm)"); "touching" when ok.
  std::string describe(const robot::RobotModel& model, const TouchTolerance& tolerance) const;
};

/// A gripper link's pose in its arm's tool frame at a finger opening.
struct GripperLinkPose {
  int link = -1;
  bool fingertip = false;  ///< one of the arm's touch_links
  Configuration X_TL;      ///< the link frame in the tool frame
};

/// The arm's touch links that have collision geometry (fingertips, first), then the
/// rest of robot::gripperLinks (palm), with the fingers at `opening` [m] (gripper
/// joint = joint_per_opening * opening; FK at the model's default joints: only the
/// gripper's own joint moves its links relative to the tool frame).
std::vector<GripperLinkPose> gripperInTool(const robot::RobotModel& model, int arm, double opening);

/// True when some link of `gripper` (fingertips included), the tool frame at X_OT,
/// overlaps `object` (at the identity): for a gripper that must be clear, e.g. open
/// on its approach.
bool gripperOverlaps(const robot::RobotModel& model, const std::vector<GripperLinkPose>& gripper,
                     const collision::CollisionShape& object, const Configuration& X_OT);

/// "touching", "gap", "sunk", "collision".
const char* toString(GraspTouch::Status status);

/// The gripper of arm `arm` with its tool frame at X_OT in the object's frame and its
/// fingers at `opening` [m] (gripper joint = joint_per_opening * opening), against
/// `object` at the identity. `object_mesh` is the object's closed mesh for the
/// inside test (may be null: no inside test). An arm without touch links is
/// "touching" with no fingertip measured; thread-safe.
GraspTouch touchAt(const robot::RobotModel& model, int arm, const collision::CollisionShape& object,
                   const geometry::Mesh* object_mesh, const Configuration& X_OT, double opening,
                   const TouchTolerance& tolerance);

/// The check of one grasp for one arm.
struct GraspTouchCheck {
  int grasp = -1;  ///< index in GraspSet::grasps
  GraspTouch touch;
};

struct [[nodiscard]] TouchReport {
  std::vector<GraspTouchCheck> checks;  ///< every (grasp, arm with a gripper) in file order, then arm order
  TouchTolerance tolerance;
  int failures() const;
  const GraspTouchCheck* firstFailure() const;  ///< nullptr when every check passed
  double maxGap() const;                        ///< over every fingertip of every check [m]
  double maxDepth() const;                      ///< [m]
};

/// Every grasp of `set` for every arm it is for that has a gripper, against the
/// object `object` (the scene's movable shape, in its own frame), with the set's tolerance.
TouchReport checkTouch(const GraspSet& set, const robot::RobotModel& model, const geometry::Shape& object);

/// @throws InputError (the set's file, field "grasps[i]") naming the first grasp of
/// `report` that fails, its id, the arm, the link and the measured gap or depth.
void requireTouch(const TouchReport& report, const GraspSet& set, const robot::RobotModel& model);

}  // namespace regrip::grasps
