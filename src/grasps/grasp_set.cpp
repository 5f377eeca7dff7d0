#include "regrip/grasps/grasp_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "regrip/core/error.hpp"
#include "regrip/core/hash.hpp"
#include "regrip/io/yaml_reader.hpp"

namespace regrip::grasps {

namespace {

using io::Reader;
constexpr const char* kGraspsFormat = "regrip-grasps/1";

GripperTranslation readTranslation(const Reader& r) {
  r.onlyKeys({"direction", "desired_distance", "min_distance"});
  GripperTranslation t;
  t.direction = r["direction"].vec3();
  if (!(t.direction.norm() > 1e-9)) r["direction"].fail("must be non-zero");
  t.direction.normalize();
  t.desired_distance = r["desired_distance"].number();
  t.min_distance = r.numberOr("min_distance", 0.0);
  if (t.min_distance < 0 || t.desired_distance < t.min_distance)
    r["desired_distance"].fail("need 0 <= min_distance <= desired_distance");
  return t;
}

double readOpening(const Reader& r) {
  r.onlyKeys({"opening"});
  const double o = r["opening"].number();
  if (o < 0) r["opening"].fail("must be >= 0");
  return o;
}

}  // namespace

void TouchTolerance::validate(const std::string& file) const {
  if (!(max_gap >= 0) || !std::isfinite(max_gap)) throw InputError(file, "touch.max_gap", "must be a length >= 0 [m]");
  if (!(max_depth >= 0) || !std::isfinite(max_depth))
    throw InputError(file, "touch.max_depth", "must be a length >= 0 [m]");
}

bool Grasp::forArm(const std::string& arm) const {
  return arms.empty() || std::find(arms.begin(), arms.end(), arm) != arms.end();
}

std::vector<int> GraspSet::forArm(const std::string& arm) const {
  std::vector<int> r;
  for (std::size_t i = 0; i < grasps.size(); ++i)
    if (grasps[i].forArm(arm)) r.push_back(int(i));
  return r;
}

std::string GraspSet::hash() const {
  std::string text = object + "\n";
  char buf[512];
  for (const auto& g : grasps) {
    const auto& X = g.grasp_pose;
    std::snprintf(buf, sizeof buf, "%s %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g", g.id.c_str(), X.p.x(),
                  X.p.y(), X.p.z(), X.q.w(), X.q.x(), X.q.y(), X.q.z(), g.opening, g.pre_grasp_opening);
    text += buf;
    for (const auto& a : g.arms) text += " " + a;
    text += "\n";
  }
  return Fnv1a().add(text).hex();
}

GraspSet loadGraspSet(const std::filesystem::path& file) {
  const Reader top = Reader::loadFile(file.string());
  top.onlyKeys({"format", "object", "touch", "grasps"});
  const std::string f = top["format"].string();
  if (f != kGraspsFormat)
    top["format"].fail("unsupported format '" + f + "' (this regrip reads '" + kGraspsFormat + "')");
  GraspSet set;
  set.file = file;
  set.object = top["object"].string();
  if (top.has("touch")) {
    const Reader t = top["touch"];
    t.onlyKeys({"max_gap", "max_depth"});
    set.touch.max_gap = t.numberOr("max_gap", set.touch.max_gap);
    set.touch.max_depth = t.numberOr("max_depth", set.touch.max_depth);
    set.touch.validate(file.string());
  }
  const Reader list = top["grasps"];
  if (list.size() == 0) list.fail("at least one grasp is needed");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Reader r = list[i];
    r.onlyKeys({"id", "arms", "grasp_pose", "grasp_posture", "pre_grasp_posture", "pre_grasp_approach",
                "post_grasp_retreat", "grasp_quality"});
    Grasp g;
    g.id = r["id"].string();
    if (!ids.insert(g.id).second) r["id"].fail("duplicate grasp id '" + g.id + "'");
    if (r.has("arms")) {
      const Reader a = r["arms"];
      for (std::size_t k = 0; k < a.size(); ++k) g.arms.push_back(a[k].string());
    }
    g.grasp_pose = r["grasp_pose"].pose();
    g.opening = readOpening(r["grasp_posture"]);
    g.pre_grasp_opening = r.has("pre_grasp_posture") ? readOpening(r["pre_grasp_posture"]) : g.opening;
    if (g.pre_grasp_opening < g.opening) r["pre_grasp_posture"].fail("opening must be >= grasp_posture's opening");
    if (r.has("pre_grasp_approach")) g.pre_grasp_approach = readTranslation(r["pre_grasp_approach"]);
    if (r.has("post_grasp_retreat")) g.post_grasp_retreat = readTranslation(r["post_grasp_retreat"]);
    g.quality = r.numberOr("grasp_quality", 1.0);
    set.grasps.push_back(std::move(g));
  }
  return set;
}

void writeGraspSet(const GraspSet& set, const std::filesystem::path& file, const std::string& comment) {
  auto num = [](double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return std::string(buf);
  };
  auto vec = [&](const Eigen::Vector3d& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; };
  auto translation = [&](const GripperTranslation& t) {
    return "{direction: " + vec(t.direction) + ", desired_distance: " + num(t.desired_distance) +
           ", min_distance: " + num(t.min_distance) + "}";
  };
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << "format: " << kGraspsFormat << "\nobject: " << set.object << "\n";
  if (set.touch != TouchTolerance{})
    out << "touch: {max_gap: " << num(set.touch.max_gap) << ", max_depth: " << num(set.touch.max_depth) << "}\n";
  out << "grasps:\n";
  for (const Grasp& g : set.grasps) {
    const auto& X = g.grasp_pose;
    out << "  - id: " << g.id << "\n";
    if (!g.arms.empty()) {
      out << "    arms: [";
      for (std::size_t i = 0; i < g.arms.size(); ++i) out << (i ? ", " : "") << g.arms[i];
      out << "]\n";
    }
    out << "    grasp_pose: {p: " << vec(X.p) << ", q: [" << num(X.q.w()) << ", " << num(X.q.x()) << ", "
        << num(X.q.y()) << ", " << num(X.q.z()) << "]}\n"
        << "    grasp_posture: {opening: " << num(g.opening) << "}\n"
        << "    pre_grasp_posture: {opening: " << num(g.pre_grasp_opening) << "}\n"
        << "    pre_grasp_approach: " << translation(g.pre_grasp_approach) << "\n"
        << "    post_grasp_retreat: " << translation(g.post_grasp_retreat) << "\n"
        << "    grasp_quality: " << num(g.quality) << "\n";
  }
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream f(tmp);
    f << out.str();
    if (!f.flush()) throw InputError(file.string(), "", "cannot write the grasp set");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw InputError(file.string(), "", "cannot write the grasp set: " + ec.message());
}

void validateGraspSet(const GraspSet& set, const robot::RobotModel& model) {
  const std::string file = set.file.string();
  for (std::size_t i = 0; i < set.grasps.size(); ++i) {
    const Grasp& g = set.grasps[i];
    const std::string field = "grasps[" + std::to_string(i) + "]";
    for (std::size_t k = 0; k < g.arms.size(); ++k)
      if (model.armIndex(g.arms[k]) < 0)
        throw InputError(file, field + ".arms[" + std::to_string(k) + "]",
                         "robot '" + model.name() + "' has no arm '" + g.arms[k] + "'");
    for (const auto& arm : model.arms()) {
      if (!g.forArm(arm.name) || arm.gripper_variable < 0) continue;
      if (g.pre_grasp_opening > arm.max_opening + 1e-12)
        throw InputError(
            file, field + ".pre_grasp_posture.opening",
            "wider than arm '" + arm.name + "''s gripper opens (" + std::to_string(arm.max_opening) + " m)");
    }
  }
}

}  // namespace regrip::grasps
