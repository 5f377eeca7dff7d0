#pragma once
// Grasp sets of a ring made from its parameters (paper section III-B, Fig. 2:
// "several points along the ring are allowed for grasping, and for each, grasps
// can be 'aligned' or 'side'"). The bundled set data/puzzles/ring_card/grasps.yaml
// is this layout with its default parameters: 12 points x {aligned, side}. Finer
// sets (more points, roll variants about the approach axis) measure how the
// planner scales with the number of grasps (docs/benchmarks.md, "Scaling with
// the number of grasps"). Puzzle-specific: the ring of the ring-and-card puzzle,
// not a general grasp planner.
#include <string>
#include <vector>

#include "regrip/core/configuration.hpp"
#include "regrip/grasps/grasp_set.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::grasps {

/// The two approach kinds of the paper's Fig. 2, in the ring's frame (the ring in
/// its local x-y plane, axis z, the gap centred on +x). The tool's x axis is the
/// approach direction, y the fingers' closing direction, the tool origin on the
/// tube's centre circle (docs/robot.md, "grasps.yaml").
enum class RingGraspKind {
  kAligned,  ///< in the ring's plane, radially from outside: x = -radial, y = ring axis
  kSide,     ///< across the ring's plane from +z: x = -axis, y = radial
};
const char* toString(RingGraspKind kind);

struct RingGraspParams {
  std::string object = "ring";  ///< the scene's movable object
  double radius = 0.05;         ///< the tube's centre circle [m]
  /// Angles of the first and last point from the gap's centre (+x), about +z [deg];
  /// the points are evenly spaced between them, both included.
  double first_deg = 25, last_deg = 335;
  int points_along = 12;  ///< points along the ring (>= 1; 1: at first_deg)
  std::vector<RingGraspKind> kinds{RingGraspKind::kAligned, RingGraspKind::kSide};
  /// Roll variants: the tool turned about its approach axis by these angles [deg].
  /// A parallel gripper pinches the round tube only with its closing direction
  /// across the tube, so 0 and 180 are the physical ones.
  std::vector<double> rolls_deg{0};
  std::vector<std::string> arms{"left", "right"};  ///< empty: every arm
  double opening = 0.008;                          ///< grasp_posture: on the 8 mm tube [m]
  double pre_grasp_opening = 0.03;                 ///< pre_grasp_posture [m]
  double translation_distance = 0.08;              ///< desired_distance of approach and retreat [m]
  double translation_min_distance = 0.04;          ///< min_distance of approach and retreat [m]
  /// @throws InputError naming the field for an invalid value.
  void validate() const;
};

/// The defaults with the puzzle's ring: its centre-circle radius
/// (scene::RingCardLayout::ring_radius) and the movable object's name.
/// @throws InputError when the puzzle is not the ring-and-card one.
RingGraspParams ringGraspParamsFor(const scene::Puzzle& puzzle);

/// `base` resized to `per_arm` grasps for each arm (every grasp is for every arm of
/// `base.arms`), two kinds: below 48, one roll (0) and per_arm / 2 points (the
/// bundled set at 24); from 48 on, rolls {0, 180} and per_arm / 4 points (96: 24
/// points, 384: 96 points, 3.3 degrees apart).
/// @throws InputError (field "per_arm") when per_arm is not even (below 48), not a
/// multiple of 4 (from 48), or below 2; or when base has other than the two kinds.
RingGraspParams ringGraspsPerArm(RingGraspParams base, int per_arm);

/// X_OT of a grasp of `kind` at angle theta [rad] about the ring's axis from +x,
/// rolled by `roll` [rad] about the tool's x axis (right-handed).
Configuration ringGraspPose(double radius, RingGraspKind kind, double theta, double roll);

/// The set: for each kind, for each point (in angle order), for each roll, one
/// grasp with id <kind>_<angle in whole degrees, 3 digits> (one decimal when the
/// points are closer than 1 degree), suffixed _r<roll in [0, 360)> for a non-zero
/// roll, e.g. aligned_025, side_335_r180. `file` stays empty.
/// @throws InputError for invalid parameters.
GraspSet makeRingGraspSet(const RingGraspParams& params);

}  // namespace regrip::grasps
