#include "app/viewer/view_data.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "regrip/core/error.hpp"
#include "regrip/roadmap/store.hpp"

namespace regrip::app::viewer {

namespace {

using nlohmann::json;

/// Rounds to a multiple of `step` so the JSON stays short: nlohmann writes the
/// shortest decimal that reads back as the same double.
double roundTo(double x, double step) { return std::round(x / step) * step; }

/// Positions to 1 µm, quaternion entries to 1e-7: far below what a page can show.
constexpr double kPositionStep = 1e-6;
constexpr double kQuaternionStep = 1e-7;

double sixDigits(double x) {
  if (!std::isfinite(x) || x == 0) return x;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return std::stod(buf);
}

json poseJson(const Configuration& X) {
  return {{"p", {roundTo(X.p.x(), kPositionStep), roundTo(X.p.y(), kPositionStep), roundTo(X.p.z(), kPositionStep)}},
          {"q",
           {roundTo(X.q.w(), kQuaternionStep), roundTo(X.q.x(), kQuaternionStep), roundTo(X.q.y(), kQuaternionStep),
            roundTo(X.q.z(), kQuaternionStep)}}};
}

json meshJson(const geometry::Mesh& mesh) {
  std::vector<double> v;
  v.reserve(3 * mesh.vertices.size());
  for (const auto& x : mesh.vertices)
    for (int k = 0; k < 3; ++k) v.push_back(roundTo(x[k], kPositionStep));
  std::vector<int> t;
  t.reserve(3 * mesh.triangles.size());
  for (const auto& tri : mesh.triangles) t.insert(t.end(), tri.begin(), tri.end());
  return {{"vertices", v}, {"triangles", t}};
}

const char* roleName(scene::Role r) {
  switch (r) {
    case scene::Role::kFixed:
      return "fixed";
    case scene::Role::kObstacle:
      return "obstacle";
    case scene::Role::kMovable:
      return "movable";
  }
  return "fixed";
}

/// Meshes are shared by id: the movable object's one mesh serves the ghosts and
/// the animated object.
class MeshTable {
 public:
  std::string add(const std::string& name, const std::shared_ptr<const geometry::Mesh>& mesh) {
    if (auto it = ids_.find(mesh.get()); it != ids_.end()) return it->second;
    std::string id = name;
    for (int k = 2; table_.contains(id); ++k) id = name + "#" + std::to_string(k);
    ids_[mesh.get()] = id;
    table_[id] = meshJson(*mesh);
    return id;
  }
  const json& table() const { return table_; }

 private:
  std::map<const geometry::Mesh*, std::string> ids_;
  json table_ = json::object();
};

json objectJson(const scene::SceneObject& o, scene::Role role, MeshTable& meshes) {
  return {{"name", o.name},
          {"role", roleName(role)},
          {"shape_type", o.shape_type},
          {"mesh", meshes.add(o.name, o.shape.mesh)},
          {"pose", poseJson(o.pose)}};
}

json roadmapJson(const scene::Scene& scene, const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string(), "", "roadmap store not found (build one with `regrip roadmap build`)");
  const auto store = roadmap::RoadmapStore::open(file, scene.geometryHash(), false);
  const roadmap::Graph graph = store.loadGraph(Metric(scene.metric_length));
  const int n = graph.vertexCount();
  std::vector<double> positions, costs;
  positions.reserve(3 * n);
  costs.reserve(n);
  double lo = 0, hi = 0;
  for (int v = 0; v < n; ++v) {
    const auto& X = graph.vertex(v);
    for (int k = 0; k < 3; ++k) positions.push_back(roundTo(X.p[k], kPositionStep));
    const double c = sixDigits(graph.cost(v));
    costs.push_back(c);
    lo = v == 0 ? c : std::min(lo, c);
    hi = v == 0 ? c : std::max(hi, c);
  }
  std::vector<int> edges;
  edges.reserve(2 * graph.edgeCount());
  for (const auto& e : graph.edges()) {
    edges.push_back(e.a);
    edges.push_back(e.b);
  }
  return {{"store", file.string()}, {"vertex_count", n}, {"edge_count", graph.edgeCount()},
          {"positions", positions}, {"costs", costs},    {"cost_min", lo},
          {"cost_max", hi},         {"edges", edges},    {"metadata", store.metadata()}};
}

json pathJson(const ObjectPath& path, const Metric& metric) {
  json waypoints = json::array();
  std::vector<double> times;
  double length = 0;
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) {
    if (i > 0) length += metric(path.waypoints[i - 1], path.waypoints[i]);
    waypoints.push_back(poseJson(path.waypoints[i]));
    times.push_back(sixDigits(length / kPathSpeed));
  }
  json j{{"source", path.file.string()},
         {"waypoints", waypoints},
         {"times", times},
         {"length", sixDigits(length)},
         {"speed", kPathSpeed}};
  if (!path.status.empty()) j["status"] = path.status;
  return j;
}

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

ObjectPath readObjectPath(const std::filesystem::path& file) {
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
  ObjectPath out;
  out.file = file;
  if (j.contains("status")) {
    if (!j["status"].is_string()) throw InputError(f, "status", "must be a string");
    out.status = j["status"].get<std::string>();
  }
  if (j.contains("problem")) {
    if (!j["problem"].is_string()) throw InputError(f, "problem", "must be a string");
    out.problem = j["problem"].get<std::string>();
  }
  if (!j.contains("path")) throw InputError(f, "path", "missing");
  const json& path = j["path"];
  if (!path.is_array()) throw InputError(f, "path", "must be a list of {p, q} waypoints");
  if (path.empty())
    throw InputError(f, "path", "is empty" + (out.status.empty() ? std::string() : " (status: " + out.status + ")"));
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string field = "path[" + std::to_string(i) + "]";
    const json& w = path[i];
    if (!w.is_object() || !w.contains("p") || !w.contains("q"))
      throw InputError(f, field, "must be an object with `p` [x, y, z] and `q` [w, x, y, z]");
    const Eigen::VectorXd p = numbers(w["p"], 3, f, field + ".p");
    const Eigen::VectorXd q = numbers(w["q"], 4, f, field + ".q");
    if (std::abs(q.norm() - 1.0) > 1e-3)
      throw InputError(f, field + ".q", "is not a unit quaternion (norm " + std::to_string(q.norm()) + ")");
    out.waypoints.emplace_back(Eigen::Vector3d(p[0], p[1], p[2]),
                               Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized());
  }
  return out;
}

json buildViewData(const ViewInputs& in) {
  const scene::Scene& scene = in.puzzle.scene;
  const Metric metric(scene.metric_length);
  MeshTable meshes;
  json objects = json::array();
  for (const auto& o : scene.fixed) objects.push_back(objectJson(o, o.role, meshes));

  json problem = nullptr;
  std::string title = scene.name;
  if (in.problem) {
    const scene::Problem& p = in.puzzle.problems.get(*in.problem);
    for (const auto& o : p.obstacles) objects.push_back(objectJson(o, scene::Role::kObstacle, meshes));
    problem = {
        {"name", p.name}, {"description", p.description}, {"start", poseJson(p.start)}, {"goal", poseJson(p.goal)}};
    title += " · " + p.name;
  }
  const json movable{{"name", scene.movable.name},
                     {"shape_type", scene.movable.shape_type},
                     {"mesh", meshes.add(scene.movable.name, scene.movable.shape.mesh)}};

  json data{{"format", kFormat},
            {"generator", "regrip 0.1.0"},
            {"title", title},
            {"units", "m"},
            {"up", {0, 0, 1}},
            {"scene",
             {{"name", scene.name},
              {"file", scene.file.string()},
              {"metric_length", scene.metric_length},
              {"workspace",
               {{"min", {scene.workspace_min.x(), scene.workspace_min.y(), scene.workspace_min.z()}},
                {"max", {scene.workspace_max.x(), scene.workspace_max.y(), scene.workspace_max.z()}}}}}},
            {"meshes", meshes.table()},
            {"objects", objects},
            {"movable", movable},
            {"problem", problem},
            {"roadmap", in.store ? roadmapJson(scene, *in.store) : json(nullptr)},
            {"path", in.path ? pathJson(*in.path, metric) : json(nullptr)},
            // Reserved for the robot and manipulation layers (docs/viewer.md).
            {"robot", nullptr},
            {"plan", nullptr}};
  return data;
}

}  // namespace regrip::app::viewer
