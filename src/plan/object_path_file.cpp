#include "regrip/plan/object_path_file.hpp"

#include <cmath>
#include <fstream>

#include "regrip/core/error.hpp"

namespace regrip::plan {

using nlohmann::json;

namespace {

bool isFiniteNumber(const json& v) { return v.is_number() && std::isfinite(v.get<double>()); }

Eigen::VectorXd numbers(const json& v, int n, const std::string& file, const std::string& field) {
  if (!v.is_array() || int(v.size()) != n)
    throw InputError(file, field, "must be a list of " + std::to_string(n) + " numbers");
  Eigen::VectorXd out(n);
  for (int k = 0; k < n; ++k) {
    if (!isFiniteNumber(v[k])) throw InputError(file, field, "entry " + std::to_string(k) + " is not a finite number");
    out[k] = v[k].get<double>();
  }
  return out;
}

}  // namespace

json poseToJson(const Configuration& X) {
  return {{"p", {X.p.x(), X.p.y(), X.p.z()}}, {"q", {X.q.w(), X.q.x(), X.q.y(), X.q.z()}}};
}

Configuration poseFromJson(const json& j, const std::string& file, const std::string& field) {
  if (!j.is_object() || !j.contains("p") || !j.contains("q"))
    throw InputError(file, field, "must be an object with `p` [x, y, z] and `q` [w, x, y, z]");
  const Eigen::VectorXd p = numbers(j["p"], 3, file, field + ".p");
  const Eigen::VectorXd q = numbers(j["q"], 4, file, field + ".q");
  if (std::abs(q.norm() - 1.0) > 1e-3)
    throw InputError(file, field + ".q", "is not a unit quaternion (norm " + std::to_string(q.norm()) + ")");
  return {Eigen::Vector3d(p[0], p[1], p[2]), Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized()};
}

json toJson(const std::vector<Configuration>& path) {
  json j = json::array();
  for (const auto& X : path) j.push_back(poseToJson(X));
  return j;
}

std::vector<Configuration> objectPathFromJson(const json& j, const std::string& file, const std::string& field) {
  if (!j.is_array()) throw InputError(file, field, "must be a list of {p, q} waypoints");
  if (j.empty()) throw InputError(file, field, "is empty");
  std::vector<Configuration> out;
  out.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i)
    out.push_back(poseFromJson(j[i], file, field + "[" + std::to_string(i) + "]"));
  return out;
}

ObjectPathFile readObjectPathFile(const std::filesystem::path& file) {
  const std::string f = file.string();
  std::ifstream in(file);
  if (!in) throw InputError(f, "", "cannot open the path file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(f, "", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object())
    throw InputError(f, "", "must be a JSON object with a `path` (as `regrip plan object --json` writes)");
  ObjectPathFile out;
  for (const char* key : {"status", "problem"})
    if (j.contains(key)) {
      if (!j[key].is_string()) throw InputError(f, key, "must be a string");
      (std::string(key) == "status" ? out.status : out.problem) = j[key].get<std::string>();
    }
  if (!j.contains("path")) throw InputError(f, "path", "missing");
  if (j["path"].is_array() && j["path"].empty())
    throw InputError(f, "path", "is empty" + (out.status.empty() ? std::string() : " (status: " + out.status + ")"));
  out.path = objectPathFromJson(j["path"], f, "path");
  return out;
}

}  // namespace regrip::plan
