#include "regrip/grasps/ring_grasps.hpp"

#include <cmath>
#include <cstdio>
#include <set>

#include "regrip/core/error.hpp"
#include "regrip/scene/ring_card.hpp"

namespace regrip::grasps {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

/// The angle [deg] written into an id: `decimals` after the point, 3 digits before.
std::string angleText(double deg, int decimals) {
  char buf[32];
  if (decimals == 0)
    std::snprintf(buf, sizeof buf, "%03ld", std::lround(deg));
  else
    std::snprintf(buf, sizeof buf, "%0*.*f", 4 + decimals, decimals, deg);
  return buf;
}

}  // namespace

const char* toString(RingGraspKind kind) { return kind == RingGraspKind::kAligned ? "aligned" : "side"; }

void RingGraspParams::validate() const {
  if (object.empty()) throw InputError("", "object", "must not be empty");
  if (!(radius > 0) || !std::isfinite(radius)) throw InputError("", "radius", "must be a positive length [m]");
  if (!std::isfinite(first_deg) || !std::isfinite(last_deg) || first_deg < 0 || last_deg > 360 || last_deg < first_deg)
    throw InputError("", "first_deg", "need 0 <= first_deg <= last_deg <= 360");
  if (points_along < 1) throw InputError("", "points_along", "must be at least 1");
  if (points_along > 1 && last_deg == first_deg)
    throw InputError("", "points_along", "several points need last_deg > first_deg");
  if (kinds.empty()) throw InputError("", "kinds", "at least one approach kind is needed");
  if (rolls_deg.empty()) throw InputError("", "rolls", "at least one roll (0 for none) is needed");
  std::set<long> rolls;
  for (double r : rolls_deg) {
    if (!std::isfinite(r)) throw InputError("", "rolls", "must be finite angles [deg]");
    if (!rolls.insert(std::lround(std::fmod(std::fmod(r, 360) + 360, 360))).second)
      throw InputError("", "rolls", "two rolls are the same angle (in whole degrees, modulo 360)");
  }
  if (!(opening >= 0) || !(pre_grasp_opening >= opening))
    throw InputError("", "opening", "need 0 <= opening <= pre_grasp_opening");
  if (!(translation_min_distance >= 0) || !(translation_distance >= translation_min_distance))
    throw InputError("", "translation_distance", "need 0 <= min distance <= distance");
}

RingGraspParams ringGraspParamsFor(const scene::Puzzle& puzzle) {
  RingGraspParams p;
  p.object = puzzle.scene.movable.name;
  p.radius = scene::RingCardLayout::fromPuzzle(puzzle).ring_radius;
  return p;
}

RingGraspParams ringGraspsPerArm(RingGraspParams base, int per_arm) {
  if (base.kinds.size() != 2) throw InputError("", "kinds", "a size per arm needs both kinds (aligned, side)");
  const bool rolled = per_arm >= 48;
  if (per_arm < 2 || per_arm % (rolled ? 4 : 2) != 0)
    throw InputError(
        "", "per_arm",
        "must be an even number below 48 or a multiple of 4 from 48 on (got " + std::to_string(per_arm) + ")");
  base.rolls_deg = rolled ? std::vector<double>{0, 180} : std::vector<double>{0};
  base.points_along = per_arm / (rolled ? 4 : 2);
  return base;
}

Configuration ringGraspPose(double radius, RingGraspKind kind, double theta, double roll) {
  const Eigen::Vector3d radial(std::cos(theta), std::sin(theta), 0), axis = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d R;  // columns: the tool's x (approach), y (closing), z in the ring's frame
  if (kind == RingGraspKind::kAligned) {
    R.col(0) = -radial;
    R.col(1) = axis;
  } else {
    R.col(0) = -axis;
    R.col(1) = radial;
  }
  R.col(2) = R.col(0).cross(R.col(1));
  const Eigen::Matrix3d rolled = R * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return Configuration(radius * radial, Eigen::Quaterniond(rolled).normalized());
}

GraspSet makeRingGraspSet(const RingGraspParams& params) {
  params.validate();
  const int n = params.points_along;
  const double step = n > 1 ? (params.last_deg - params.first_deg) / (n - 1) : 0;
  // Whole degrees name the points unless they are closer than that.
  const int decimals = n == 1 || step >= 1 ? 0 : step >= 0.1 ? 1 : 2;
  GraspSet set;
  set.object = params.object;
  std::set<std::string> ids;
  for (RingGraspKind kind : params.kinds)
    for (int k = 0; k < n; ++k) {
      const double deg = params.first_deg + k * step;
      for (double roll : params.rolls_deg) {
        const long roll_whole = std::lround(std::fmod(std::fmod(roll, 360) + 360, 360)) % 360;
        Grasp g;
        g.id = std::string(toString(kind)) + "_" + angleText(deg, decimals);
        if (roll_whole != 0) g.id += "_r" + angleText(double(roll_whole), 0);
        if (!ids.insert(g.id).second)
          throw InputError("", "kinds", "the same approach kind is listed twice (grasp id '" + g.id + "')");
        g.arms = params.arms;
        g.grasp_pose = ringGraspPose(params.radius, kind, deg * kDeg, roll * kDeg);
        g.opening = params.opening;
        g.pre_grasp_opening = params.pre_grasp_opening;
        g.pre_grasp_approach = {Eigen::Vector3d::UnitX(), params.translation_distance, params.translation_min_distance};
        g.post_grasp_retreat = {-Eigen::Vector3d::UnitX(), params.translation_distance,
                                params.translation_min_distance};
        set.grasps.push_back(std::move(g));
      }
    }
  return set;
}

}  // namespace regrip::grasps
