#include "regrip/grasps/antipodal.hpp"

#include <chrono>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "regrip/collision/world.hpp"
#include "regrip/core/error.hpp"
#include "regrip/core/rng.hpp"
#include "regrip/geometry/ray_cast.hpp"
#include "regrip/grasps/touch.hpp"

namespace regrip::grasps {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw InputError("", field, what);
}

/// Area-weighted surface points: the cumulative areas, searched by a uniform draw.
class SurfaceSampler {
 public:
  explicit SurfaceSampler(const geometry::Mesh& mesh) : mesh_(mesh) {
    double sum = 0;
    for (int i = 0; i < int(mesh.triangles.size()); ++i) cumulative_.push_back(sum += geometry::triangleArea(mesh, i));
  }
  /// A point uniform on the surface and its triangle.
  std::pair<Eigen::Vector3d, int> sample(Rng& rng) const {
    const double u = rng.uniform01() * cumulative_.back();
    const int i =
        int(std::min<std::ptrdiff_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), u) - cumulative_.begin(),
                                     std::ptrdiff_t(cumulative_.size()) - 1));
    // Uniform on the triangle: sqrt of one draw (Osada et al., "Shape distributions").
    const double r1 = std::sqrt(rng.uniform01()), r2 = rng.uniform01();
    const auto& t = mesh_.triangles[std::size_t(i)];
    const Eigen::Vector3d p =
        (1 - r1) * mesh_.vertices[t[0]] + r1 * (1 - r2) * mesh_.vertices[t[1]] + r1 * r2 * mesh_.vertices[t[2]];
    return {p, i};
  }

 private:
  const geometry::Mesh& mesh_;
  std::vector<double> cumulative_;
};

/// The surface's area-weighted centroid and its thinnest principal axis.
std::pair<Eigen::Vector3d, Eigen::Vector3d> centroidAndThinAxis(const geometry::Mesh& mesh) {
  double area = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i = 0; i < int(mesh.triangles.size()); ++i) {
    const auto& t = mesh.triangles[std::size_t(i)];
    const double a = geometry::triangleArea(mesh, i);
    c += a * (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3;
    area += a;
  }
  c /= area;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& v : mesh.vertices) cov += (v - c) * (v - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  return {c, es.eigenvectors().col(0)};  // eigenvalues ascending: the least spread
}

/// A unit vector perpendicular to unit `d`: `v`'s part across d when it has one
/// (at least sin 15 deg of |v|), else nullopt.
std::optional<Eigen::Vector3d> across(const Eigen::Vector3d& v, const Eigen::Vector3d& d) {
  const Eigen::Vector3d w = v - v.dot(d) * d;
  if (!(w.norm() > std::sin(15 * kDeg) * v.norm()) || !(v.norm() > 0)) return std::nullopt;
  return w.normalized();
}

double rotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return 2 * std::acos(std::min(1.0, std::abs(a.dot(b))));
}

}  // namespace

void AntipodalParams::validate() const {
  require(count >= 1, "count", "must be at least 1");
  require(max_samples >= 0, "max_samples", "must be >= 0 (0: 100 x count)");
  require(friction_half_angle_deg > 0 && friction_half_angle_deg < 90, "friction_half_angle_deg",
          "must be in (0, 90) degrees");
  require(approaches >= 1, "approaches", "must be at least 1");
  require(min_opening >= 0 && std::isfinite(min_opening), "min_opening", "must be a length >= 0 [m]");
  require(pre_grasp_clearance >= 0 && std::isfinite(pre_grasp_clearance), "pre_grasp_clearance",
          "must be a length >= 0 [m]");
  require(approach_min_distance >= 0 && approach_distance >= approach_min_distance && std::isfinite(approach_distance),
          "approach_distance", "need 0 <= min distance <= distance [m]");
  require(approach_step > 0 && std::isfinite(approach_step), "approach_step", "must be a length > 0 [m]");
  require(min_separation >= 0 && min_separation_deg >= 0, "min_separation", "must be >= 0");
  require(!id_prefix.empty(), "id_prefix", "must not be empty");
  require(time_budget_s >= 0 && !std::isnan(time_budget_s), "time_budget_s", "must be >= 0 [s] (0: none)");
}

AntipodalResult sampleAntipodalGrasps(const robot::RobotModel& model, const geometry::Mesh& mesh,
                                      const std::string& object, const AntipodalParams& P,
                                      const TouchTolerance& touch) {
  P.validate();
  touch.validate();
  if (mesh.triangles.empty() || !mesh.isWatertight())
    throw InputError("", "object", "'" + object + "' is not a closed mesh: the inward ray needs a surface to leave by");
  std::vector<int> arms;
  if (P.arms.empty()) {
    for (int a = 0; a < int(model.arms().size()); ++a)
      if (model.arm(a).gripper_variable >= 0) arms.push_back(a);
    if (arms.empty()) throw InputError("", "arms", "robot '" + model.name() + "' has no arm with a gripper");
  } else {
    for (const auto& name : P.arms) {
      const int a = model.armIndex(name);
      if (a < 0) throw InputError("", "arms", "robot '" + model.name() + "' has no arm '" + name + "'");
      if (model.arm(a).gripper_variable < 0) throw InputError("", "arms", "arm '" + name + "' has no gripper");
      arms.push_back(a);
    }
  }

  AntipodalResult res;
  res.set.object = object;
  res.set.touch = touch;
  const collision::CollisionShape shape(geometry::Shape::fromMesh(mesh));
  const SurfaceSampler sampler(mesh);
  const auto [centroid, thin_axis] = centroidAndThinAxis(mesh);
  const auto [lo, hi] = mesh.bounds();
  const double t_min = 1e-9 * std::max(1.0, (hi - lo).norm());  // leave p1's own triangle
  const double cos_cone = std::cos(P.friction_half_angle_deg * kDeg);
  const int max_samples = P.max_samples > 0 ? P.max_samples : 100 * P.count;
  Rng rng(P.seed);
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };

  while (int(res.set.grasps.size()) < P.count && res.samples < max_samples) {
    if (P.progress && res.samples > 0 && res.samples % std::max(1, P.progress_every) == 0) {
      res.seconds = elapsed();
      P.progress(res);
    }
    if (P.time_budget_s > 0 && elapsed() > P.time_budget_s) {
      res.status = AntipodalResult::Status::kTimeBudget;
      break;
    }
    ++res.samples;
    const auto [p1, tri] = sampler.sample(rng);
    const Eigen::Vector3d d = -geometry::triangleNormal(mesh, tri);  // the closing axis, into the solid
    const auto hit = geometry::castRay(mesh, p1, d, t_min);
    if (!hit || hit->normal.dot(d) <= 0) {  // no exit, or an entry: not a closed, outward-wound surface here
      ++res.no_exit;
      continue;
    }
    const double cos_2 = hit->normal.dot(d);  // at p2 the finger pushes along -d, the inward normal is -n2
    if (cos_2 < cos_cone) {
      ++res.not_antipodal;
      continue;
    }
    const double width = hit->t;
    std::vector<int> fits;
    for (int a : arms)
      if (width >= P.min_opening && width <= model.arm(a).max_opening) fits.push_back(a);
    if (fits.empty()) {
      ++res.width_refused;
      continue;
    }
    const Eigen::Vector3d c = p1 + 0.5 * width * d;
    // The first approach points at the object's centroid (from outside); where the
    // axis itself points there, along the object's thinnest axis (a flat object
    // approached across its face), else any direction across the axis.
    Eigen::Vector3d u0;
    if (auto u = across(centroid - c, d))
      u0 = *u;
    else if (auto t = across(thin_axis, d))
      u0 = *t;
    else
      u0 = *across(std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY(), d);

    bool kept_any = false, tried = false, touched = false;
    for (int k = 0; k < P.approaches; ++k) {
      const Eigen::Vector3d x = Eigen::AngleAxisd(2 * kPi * k / P.approaches, d) * u0;
      Eigen::Matrix3d R;
      R.col(0) = x;
      R.col(1) = d;
      R.col(2) = x.cross(d);
      const Configuration X_OT(c, Eigen::Quaterniond(R).normalized());
      bool duplicate = false;
      for (const Grasp& g : res.set.grasps)
        if ((g.grasp_pose.p - c).norm() < P.min_separation &&
            rotationAngle(g.grasp_pose.q, X_OT.q) < P.min_separation_deg * kDeg) {
          duplicate = true;
          break;
        }
      if (duplicate) {
        ++res.duplicates;
        continue;
      }
      tried = true;
      Grasp g;
      g.grasp_pose = X_OT;
      g.opening = width;
      g.pre_grasp_opening = width + 2 * P.pre_grasp_clearance;
      for (int a : fits) g.pre_grasp_opening = std::min(g.pre_grasp_opening, model.arm(a).max_opening);
      for (int a : fits) {
        if (!touchAt(model, a, shape, &mesh, X_OT, width, touch).ok()) continue;
        touched = true;
        // Open at the pre-grasp opening, the gripper comes in along its x axis: clear
        // of the object from the pre-grasp pose down to the grasp itself.
        const auto open = gripperInTool(model, a, g.pre_grasp_opening);
        bool clear = true;
        const int steps = int(std::ceil(P.approach_distance / P.approach_step));
        for (int s = 0; s <= steps && clear; ++s) {
          const double back = P.approach_distance * s / std::max(1, steps);
          clear = !gripperOverlaps(model, open, shape, Configuration(c - back * x, X_OT.q));
        }
        if (clear) g.arms.push_back(model.arm(a).name);
      }
      if (g.arms.empty()) continue;
      char id[96];
      std::snprintf(id, sizeof id, "%s_%03d", P.id_prefix.c_str(), int(res.set.grasps.size()));
      g.id = id;
      g.pre_grasp_approach = {Eigen::Vector3d::UnitX(), P.approach_distance, P.approach_min_distance};
      g.post_grasp_retreat = {-Eigen::Vector3d::UnitX(), P.approach_distance, P.approach_min_distance};
      g.quality = cos_2;
      res.set.grasps.push_back(std::move(g));
      kept_any = true;
      if (int(res.set.grasps.size()) == P.count) break;
    }
    if (tried && !kept_any) {
      ++res.no_approach;
      if (!touched) ++res.touch_refused;
    }
  }
  res.seconds = elapsed();
  if (res.status != AntipodalResult::Status::kTimeBudget)
    res.status =
        int(res.set.grasps.size()) >= P.count ? AntipodalResult::Status::kComplete : AntipodalResult::Status::kFewer;
  return res;
}

NoGraspReason whyNoGrasp(const AntipodalResult& r, const AntipodalParams& P) {
  if (!r.set.grasps.empty()) return {};
  const std::string n = std::to_string(r.samples) + " surface points";
  if (r.status == AntipodalResult::Status::kTimeBudget && r.samples < 10)
    return {"--time-budget", "stopped after " + n + " at the time budget: give it more time"};
  const int most = std::max({r.no_exit, r.not_antipodal, r.width_refused, r.no_approach});
  if (most == 0) return {"--samples", "no surface point tried: give more samples"};
  if (most == r.no_approach && r.touch_refused * 2 >= r.no_approach)
    return {"arms[0].tip_link",
            "of " + n + ", " + std::to_string(r.touch_refused) +
                " had antipodal contacts the gripper fits, but at no approach did its fingertips meet the object "
                "(the touch check): is the tool frame between the fingertips? Put the arm's tip_link (groups file) "
                "or its tool offset at the point the fingers close on"};
  if (most == r.no_approach)
    return {"--approaches", "of " + n + ", " + std::to_string(r.no_approach) +
                                " had no approach clear of the object for the open gripper: try more approaches"};
  if (most == r.not_antipodal)
    return {"--friction-deg", "of " + n + ", " + std::to_string(r.not_antipodal) +
                                  " had no opposite face within the friction cone of " +
                                  std::to_string(int(P.friction_half_angle_deg)) + " deg: widen it"};
  if (most == r.width_refused)
    return {"--object", "of " + n + ", " + std::to_string(r.width_refused) +
                            " were narrower than min_opening or wider than the grippers open: the object does not fit "
                            "these grippers"};
  return {"--object", "of " + n + ", " + std::to_string(r.no_exit) +
                          " had an inward ray that never left the mesh: the mesh is not closed and outward-wound"};
}

}  // namespace regrip::grasps
