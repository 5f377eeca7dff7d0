#pragma once
// Antipodal parallel-jaw grasps sampled on any closed triangle mesh, for objects
// that come without a grasp set. A grasp of a parallel-jaw gripper holds by
// friction at two contacts whose connecting line lies inside both friction cones
// (Nguyen's force closure for two soft-finger contacts; the sampler of GPD and
// Dex-Net's antipodal sampler work the same way):
//   1. a point p1 on the surface, area-weighted, and its outward normal n1;
//   2. the ray from p1 along -n1 leaves the solid at p2 (normal n2): the grasp axis
//      d = -n1, the width |p2 - p1|;
//   3. kept when n2 is within the friction cone about d (angle(n2, d) <= the
//      half-angle; at p1 the axis is the inward normal itself), when the width fits
//      the gripper, and, for each of several approach directions about the axis,
//      when the gripper at the grasp passes the touch check (grasps/touch.hpp) and
//      nothing of it, open at the pre-grasp opening, hits the object along the
//      straight approach.
// The grasps are in the format of docs/robot.md ("grasps.yaml"): the tool frame's
// y axis is the closing direction d, x the approach, the tool origin halfway
// between p1 and p2. Seeded: the same seed gives the same set.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "regrip/geometry/mesh.hpp"
#include "regrip/grasps/grasp_set.hpp"
#include "regrip/robot/model.hpp"

namespace regrip::grasps {

struct AntipodalResult;

struct AntipodalParams {
  int count = 48;          ///< grasps to find (each for every arm it fits)
  std::uint64_t seed = 1;  ///< the surface points and nothing else are random
  /// Surface points tried before giving up with fewer than `count`; 0: 100 x count.
  int max_samples = 0;
  /// Half-angle of the friction cone [deg]: mu = tan(15 deg) = 0.27, below the 0.3 to
  /// 0.5 of rubber finger pads on metal or plastic, so a kept grasp holds with
  /// friction to spare.
  double friction_half_angle_deg = 15;
  /// Approach directions about each grasp axis, evenly spaced from the one that
  /// points at the object's centroid (or, where the axis points there, along the
  /// object's thinnest principal axis): 8 = every 45 deg.
  int approaches = 8;
  double min_opening = 0.001;           ///< narrower contacts are refused [m]
  double pre_grasp_clearance = 0.011;   ///< pre-grasp opening = opening + 2 x this, at most the gripper's [m]
  double approach_distance = 0.08;      ///< pre_grasp_approach / post_grasp_retreat desired_distance [m]
  double approach_min_distance = 0.04;  ///< their min_distance [m]
  double approach_step = 0.002;         ///< the open gripper is checked every this along the approach [m]
  /// A grasp closer than this to one kept, in position [m] and in rotation [deg],
  /// is the same grasp: dropped.
  double min_separation = 0.004;
  double min_separation_deg = 25;
  std::vector<std::string> arms;  ///< arms to generate for; empty: every arm with a gripper
  std::string id_prefix = "antipodal";
  /// Wall-clock guard [s]: sampling stops here with what it has (status kTimeBudget;
  /// the set then depends on the machine's speed). 0: none.
  double time_budget_s = 120;
  /// Called every `progress_every` surface points with the result so far (may be empty).
  std::function<void(const AntipodalResult&)> progress;
  int progress_every = 200;
  /// @throws InputError naming the field (its name here) for an invalid value.
  void validate() const;
};

struct [[nodiscard]] AntipodalResult {
  enum class Status {
    kComplete,    ///< `count` grasps found
    kFewer,       ///< the samples ran out first: fewer grasps (maybe none)
    kTimeBudget,  ///< AntipodalParams::time_budget_s ran out first: fewer grasps (maybe none)
  };
  Status status = Status::kComplete;
  GraspSet set;  ///< object and touch tolerance as asked, `file` empty
  // What the samples became, for reports: each sample ends at one of these.
  int samples = 0;        ///< surface points drawn
  int no_exit = 0;        ///< the inward ray left the mesh nowhere (open mesh) or entered it again
  int not_antipodal = 0;  ///< n2 outside the friction cone
  int width_refused = 0;  ///< narrower than min_opening or wider than every gripper opens
  int no_approach = 0;    ///< no approach direction (not a duplicate) passed the touch check and a clear approach
  int touch_refused = 0;  ///< of no_approach: not one approach passed the touch check (the fingertips do not meet the object)
  double seconds = 0;     ///< wall time spent
  int duplicates = 0;     ///< candidate grasps (sample x approach) dropped as too close to one kept
};

/// Why no grasp was found, from the counts: the reason most samples ended at, and what
/// to change -- the option, or for fingertips that never meet the object the groups
/// file's tool frame (arms[i].tip_link): the fingers must straddle it. Empty when
/// grasps were found.
struct NoGraspReason {
  std::string field;  ///< "--friction-deg", "--object", "arms[0].tip_link", "--time-budget", ...
  std::string what;
};
NoGraspReason whyNoGrasp(const AntipodalResult& r, const AntipodalParams& params);

/// Grasps of `object_mesh` (closed, outward-wound, in the object's frame) for the
/// model's grippers; the set is named `object` and checked with `touch`.
/// @throws InputError (field "arms") for an arm without a gripper or unknown,
/// (field "object") for a mesh that is not closed; as AntipodalParams::validate.
AntipodalResult sampleAntipodalGrasps(const robot::RobotModel& model, const geometry::Mesh& object_mesh,
                                      const std::string& object, const AntipodalParams& params,
                                      const TouchTolerance& touch = {});

}  // namespace regrip::grasps
