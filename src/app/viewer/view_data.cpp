#include "app/viewer/view_data.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "regrip/core/error.hpp"
#include "regrip/plan/object_path_file.hpp"
#include "regrip/roadmap/store.hpp"
#include "regrip/robot/workspace.hpp"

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
          {"role", scene::toString(role)},
          {"shape_type", o.shape_type},
          {"mesh", meshes.add(o.name, o.shape.mesh)},
          {"pose", poseJson(o.pose)}};
}

/// The store's zones z(x, g), per arm, per grasp of that arm, per vertex (null where
/// the store holds no record: a vertex whose zones were never computed). Arm and
/// grasp names come from the puzzle's robot when it is loaded.
json zonesJson(const std::vector<roadmap::ZoneRecord>& zones, int vertex_count, const grasps::PuzzleRobot* pr,
               const std::string& hash, const std::string& file) {
  std::map<int, std::map<int, std::vector<std::optional<double>>>> table;  // arm -> grasp -> vertex
  if (pr) {
    for (int a = 0; a < int(pr->model->arms().size()); ++a)
      for (int g : pr->grasps.forArm(pr->model->arm(a).name))
        table[a][g].assign(std::size_t(vertex_count), std::nullopt);
  }
  std::size_t feasible = 0;
  double hi = 0;
  for (const auto& z : zones) {
    if (z.vertex < 0 || z.vertex >= vertex_count)
      throw InputError(file, "zones",
                       "a zone refers to vertex " + std::to_string(z.vertex) + " of " + std::to_string(vertex_count));
    if (pr && (z.arm < 0 || z.arm >= int(pr->model->arms().size())))
      throw InputError(file, "zones",
                       "a zone refers to arm " + std::to_string(z.arm) + ", the robot has " +
                           std::to_string(pr->model->arms().size()) + " (rebuild: regrip zones build --all)");
    if (pr && (z.grasp < 0 || z.grasp >= int(pr->grasps.grasps.size()) ||
               !pr->grasps.grasps[z.grasp].forArm(pr->model->arm(z.arm).name)))
      throw InputError(file, "zones",
                       "a zone refers to grasp " + std::to_string(z.grasp) + ", not a grasp of arm '" +
                           pr->model->arm(z.arm).name + "' in " + pr->grasps.file.string() +
                           " (rebuild: regrip zones build --all)");
    auto& column = table[z.arm][z.grasp];
    if (column.empty()) column.assign(std::size_t(vertex_count), std::nullopt);
    column[std::size_t(z.vertex)] = sixDigits(z.length);
    feasible += z.length > 0;
    hi = std::max(hi, z.length);
  }
  json arms = json::array();
  for (const auto& [a, by_grasp] : table) {
    json grasp_ids = json::array(), grasp_index = json::array(), values = json::array();
    for (const auto& [g, column] : by_grasp) {
      grasp_index.push_back(g);
      grasp_ids.push_back(pr ? pr->grasps.grasps[g].id : "grasp " + std::to_string(g));
      json col = json::array();
      for (const auto& v : column) col.push_back(v ? json(*v) : json(nullptr));
      values.push_back(col);
    }
    arms.push_back({{"arm", a},
                    {"name", pr ? pr->model->arm(a).name : "arm " + std::to_string(a)},
                    {"grasps", grasp_index},
                    {"grasp_ids", grasp_ids},
                    {"values", values}});
  }
  json grasp_poses = nullptr;
  if (pr) {
    grasp_poses = json::array();
    for (const auto& g : pr->grasps.grasps) grasp_poses.push_back({{"id", g.id}, {"pose", poseJson(g.grasp_pose)}});
  }
  return {{"records", zones.size()}, {"feasible", feasible}, {"max", sixDigits(hi)},
          {"inputs_hash", hash},     {"arms", arms},         {"grasps", grasp_poses},
          {"selected", nullptr}};
}

json roadmapJson(const scene::Scene& scene, const std::filesystem::path& file, const grasps::PuzzleRobot* pr) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string(), "", "roadmap store not found (build one with `regrip roadmap build`)");
  const auto store = roadmap::RoadmapStore::open(file, scene.geometryHash(), false);
  const roadmap::Graph graph = store.loadGraph(Metric(scene.metric_length));
  const roadmap::LearnedCosts learned = store.loadCosts();
  const int n = graph.vertexCount();
  std::vector<double> positions, orientations, costs;
  positions.reserve(3 * n);
  orientations.reserve(4 * n);
  costs.reserve(n);
  double lo = 0, hi = 0;
  for (int v = 0; v < n; ++v) {
    const auto& X = graph.vertex(v);
    for (int k = 0; k < 3; ++k) positions.push_back(roundTo(X.p[k], kPositionStep));
    for (double c : {X.q.w(), X.q.x(), X.q.y(), X.q.z()}) orientations.push_back(roundTo(c, kQuaternionStep));
    const double c = sixDigits(learned.vertex[v]);
    costs.push_back(c);
    lo = v == 0 ? c : std::min(lo, c);
    hi = v == 0 ? c : std::max(hi, c);
  }
  std::vector<int> edges;
  std::vector<double> edge_costs;  // learned edge costs (docs/learning.md), on the vertices' scale
  edges.reserve(2 * graph.edgeCount());
  edge_costs.reserve(graph.edgeCount());
  for (int e = 0; e < graph.edgeCount(); ++e) {
    edges.push_back(graph.edge(e).a);
    edges.push_back(graph.edge(e).b);
    const double c = sixDigits(learned.edge[e]);
    edge_costs.push_back(c);
    lo = n == 0 && e == 0 ? c : std::min(lo, c);
    hi = n == 0 && e == 0 ? c : std::max(hi, c);
  }
  json j{{"store", file.string()},
         {"vertex_count", n},
         {"edge_count", graph.edgeCount()},
         {"positions", positions},
         {"orientations", orientations},
         {"costs", costs},
         {"cost_min", lo},
         {"cost_max", hi},
         {"edges", edges},
         {"edge_costs", edge_costs},
         {"metadata", store.metadata()},
         {"zones", nullptr}};
  const auto zones = store.loadZones();
  if (!zones.empty()) j["zones"] = zonesJson(zones, n, pr, store.metadata("grasp_set_hash"), file.string());
  return j;
}

const char* kindName(robot::CollisionPrimitive::Kind k) {
  switch (k) {
    case robot::CollisionPrimitive::Kind::kBox:
      return "box";
    case robot::CollisionPrimitive::Kind::kSphere:
      return "sphere";
    case robot::CollisionPrimitive::Kind::kCylinder:
      return "cylinder";
    case robot::CollisionPrimitive::Kind::kMesh:
      return "mesh";
  }
  return "mesh";
}

/// The robot's collision bodies (the collision checker's primitives, drawn from
/// their picture meshes) and one state: every body-carrying link's world pose at
/// joint vector q, the root at robot.yaml's base pose.
json robotJson(const grasps::PuzzleRobot& pr, const Eigen::VectorXd& q, MeshTable& meshes) {
  const robot::RobotModel& model = *pr.model;
  robot::Workspace ws(model);
  ws.q = q;
  robot::updateKinematics(model, pr.X_WR, ws);
  json links = json::array(), poses = json::array();
  std::map<int, int> entry;  // model link -> index in `links`
  int bodies = 0;
  for (int l = 0; l < int(model.links().size()); ++l) {
    const robot::Link& link = model.links()[l];
    if (!link.hasCollision()) continue;
    json b = json::array();
    for (std::size_t k = 0; k < link.collision.size(); ++k) {
      const auto& p = link.collision[k];
      json body{{"kind", kindName(p.kind)},
                {"mesh", meshes.add("robot/" + link.name + "/" + std::to_string(k), p.mesh)},
                {"pose", poseJson(p.X_LG)}};
      switch (p.kind) {
        case robot::CollisionPrimitive::Kind::kBox:
          body["size"] = {p.box_size.x(), p.box_size.y(), p.box_size.z()};
          break;
        case robot::CollisionPrimitive::Kind::kSphere:
          body["radius"] = p.radius;
          break;
        case robot::CollisionPrimitive::Kind::kCylinder:
          body["radius"] = p.radius;
          body["length"] = p.length;
          break;
        case robot::CollisionPrimitive::Kind::kMesh:
          break;
      }
      b.push_back(body);
      ++bodies;
    }
    entry[l] = int(links.size());
    links.push_back({{"name", link.name}, {"bodies", b}});
    poses.push_back(poseJson(ws.X_WL[std::size_t(l)].configuration()));
  }
  json joint_names = json::array();
  std::vector<double> values;
  for (int v = 0; v < model.variableCount(); ++v) {
    joint_names.push_back(model.variableJoint(v).name);
    values.push_back(sixDigits(q[v]));
  }
  json arms = json::array();
  for (const auto& arm : model.arms()) {
    std::vector<double> home;
    for (std::size_t i = 0; i < arm.variables.size(); ++i) home.push_back(arm.home[int(i)]);
    const Configuration X_WT = ws.X_WL[std::size_t(arm.tip_link)].configuration();
    json gripper = json::array();
    for (int l : robot::gripperLinks(model, model.armIndex(arm.name)))
      gripper.push_back(
          {{"link", entry.at(l)}, {"pose", poseJson(X_WT.inverse() * ws.X_WL[std::size_t(l)].configuration())}});
    arms.push_back({{"name", arm.name},
                    {"variables", arm.variables},
                    {"home", home},
                    {"tool_link", model.links()[arm.tip_link].name},
                    {"tool_pose", poseJson(X_WT)},
                    {"gripper", gripper}});
  }
  return {{"name", model.name()},
          {"file", pr.file.string()},
          {"urdf", model.urdfFile().string()},
          {"base_pose", poseJson(pr.X_WR)},
          {"body_count", bodies},
          {"link_count", int(model.links().size())},
          {"links", links},
          {"joint_names", joint_names},
          {"arms", arms},
          {"states", json::array({{{"t", 0}, {"q", values}, {"poses", poses}}})}};
}

/// A plan's numbers: 6 decimals (1 µm, 1e-6 of a quaternion entry), printed short:
/// the decimal is parsed back, so nlohmann writes at most 6 decimals.
double sixDecimals(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6f", x);
  const double r = std::strtod(buf, nullptr);
  return r == 0 ? 0.0 : r;  // no "-0.0"
}

std::vector<double> poseArray(const Configuration& X) {
  return {sixDecimals(X.p.x()), sixDecimals(X.p.y()), sixDecimals(X.p.z()), sixDecimals(X.q.w()),
          sixDecimals(X.q.x()), sixDecimals(X.q.y()), sixDecimals(X.q.z())};
}

/// The whole plan as the page plays it (docs/viewer.md, "plan"): per point its time,
/// the object pose and every body-carrying link's pose by FK (robot::updateKinematics
/// at the point's positions: the page only places bodies), each pose written as 0
/// when it equals the previous point's (the arm that waits, the base, the torso: a
/// plan of thousands of points stays a few MB); runs of equal holders; segments; the
/// grasp switches (a point where the holders gain an arm, the first grasp included).
json planJson(const plan::Plan& pl, const std::filesystem::path& file, const grasps::PuzzleRobot& pr) {
  const robot::RobotModel& model = *pr.model;
  if (pl.robot.name != model.name())
    throw InputError(file.string(), "robot.name",
                     "the plan is for robot '" + pl.robot.name + "', the puzzle's robot is '" + model.name() + "'");
  if (pl.joint_names != plan::jointNames(model))
    throw InputError(file.string(), "joint_names", "are not the joints of robot '" + model.name() + "' in its order");
  if (pl.points.empty()) throw InputError(file.string(), "points", "the plan has no points");
  std::vector<int> links;  // the links robotJson draws, in its order
  for (int l = 0; l < int(model.links().size()); ++l)
    if (model.links()[l].hasCollision()) links.push_back(l);

  robot::Workspace ws(model);
  std::vector<std::vector<double>> previous(links.size());
  std::vector<double> previous_object;
  json times = json::array(), object = json::array(), poses = json::array();
  for (const auto& point : pl.points) {
    ws.q = point.positions;
    robot::updateKinematics(model, pr.X_WR, ws);
    json row = json::array();
    for (std::size_t k = 0; k < links.size(); ++k) {
      auto X = poseArray(ws.X_WL[std::size_t(links[k])].configuration());
      if (!poses.empty() && X == previous[k]) {
        row.push_back(0);
      } else {
        row.push_back(X);
        previous[k] = std::move(X);
      }
    }
    poses.push_back(std::move(row));
    auto O = poseArray(point.object);
    if (!object.empty() && O == previous_object) {
      object.push_back(0);
    } else {
      object.push_back(O);
      previous_object = std::move(O);
    }
    times.push_back(sixDecimals(point.time_from_start));
  }

  auto holdsJson = [](const std::vector<plan::Hold>& hs) {
    json a = json::array();
    for (const auto& h : hs) a.push_back({{"arm", h.arm}, {"grasp", h.grasp}});
    return a;
  };
  json holding = json::array(), switches = json::array();
  for (int i = 0; i < int(pl.points.size()); ++i) {
    const auto& now = pl.points[std::size_t(i)].holding;
    const std::vector<plan::Hold> none;
    const auto& before = i > 0 ? pl.points[std::size_t(i - 1)].holding : none;
    if (i > 0 && now == before) {
      holding.back()["last"] = i;
    } else {
      holding.push_back({{"first", i}, {"last", i}, {"holding", holdsJson(now)}});
    }
    for (const auto& h : now) {
      bool held = false;
      for (const auto& b : before) held = held || b.arm == h.arm;
      if (!held)
        switches.push_back({{"point", i},
                            {"t", sixDecimals(pl.points[std::size_t(i)].time_from_start)},
                            {"arm", h.arm},
                            {"grasp", h.grasp}});
    }
  }
  json segments = json::array();
  for (const auto& s : pl.segments)
    segments.push_back({{"label", plan::toString(s.label)},
                        {"arm", s.arm},
                        {"first", s.first},
                        {"last", s.last},
                        {"t0", sixDecimals(pl.points[std::size_t(s.first)].time_from_start)},
                        {"t1", sixDecimals(pl.points[std::size_t(s.last)].time_from_start)}});
  const auto& sm = pl.summary;
  return {{"source", file.string()},
          {"problem", pl.problem},
          {"robot", pl.robot.name},
          {"point_count", pl.points.size()},
          {"duration", sixDecimals(pl.points.back().time_from_start)},
          {"times", times},
          {"object", object},
          {"poses", poses},
          {"holding", holding},
          {"segments", segments},
          {"switches", switches},
          {"summary",
           {{"status", sm.status},
            {"puzzle_plan_s", sixDigits(sm.puzzle_plan_s)},
            {"grasp_selection_s", sixDigits(sm.grasp_selection_s)},
            {"plan_extraction_s", sixDigits(sm.plan_extraction_s)},
            {"grasp_switches", sm.grasp_switches},
            {"object_paths_tried", sm.object_paths_tried},
            {"dead_ends", sm.dead_ends},
            {"grasps_tested", sm.grasps_tested}}}};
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

}  // namespace

Eigen::VectorXd parseJoints(const robot::RobotModel& model, const std::vector<std::string>& items) {
  Eigen::VectorXd q = model.defaultVariables();
  auto number = [](const std::string& item, const std::string& text) {
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(x))
      throw InputError("", "--joints", "'" + item + "': '" + text + "' is not a finite number");
    return x;
  };
  auto set = [&](const std::string& item, int variable, double x) {
    const robot::Joint& J = model.variableJoint(variable);
    if (x < J.lower - 1e-9 || x > J.upper + 1e-9)
      throw InputError("", "--joints",
                       "'" + item + "': joint " + J.name + " = " + std::to_string(x) + " is outside its limits [" +
                           std::to_string(J.lower) + ", " + std::to_string(J.upper) + "]");
    q[variable] = x;
  };
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("", "--joints", "'" + item + "': expected ARM=q1,q2,... or JOINT=value");
    const std::string name = item.substr(0, eq), rest = item.substr(eq + 1);
    std::vector<std::string> parts;
    for (std::size_t pos = 0;;) {
      const auto comma = rest.find(',', pos);
      parts.push_back(rest.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos));
      if (comma == std::string::npos) break;
      pos = comma + 1;
    }
    if (const int a = model.armIndex(name); a >= 0) {
      const auto& arm = model.arm(a);
      if (parts.size() != arm.variables.size())
        throw InputError("", "--joints",
                         "'" + item + "': arm " + name + " has " + std::to_string(arm.variables.size()) + " joints, " +
                             std::to_string(parts.size()) + " values given");
      for (std::size_t i = 0; i < parts.size(); ++i) set(item, arm.variables[i], number(item, parts[i]));
      continue;
    }
    const int j = model.jointIndex(name);
    if (j < 0) {
      std::string arms;
      for (const auto& arm : model.arms()) arms += (arms.empty() ? "" : ", ") + arm.name;
      throw InputError(
          "", "--joints",
          "'" + item + "': '" + name + "' is neither an arm (" + arms + ") nor a joint of " + model.name());
    }
    const int v = model.joints()[j].variable;
    if (v < 0) throw InputError("", "--joints", "'" + item + "': joint " + name + " is fixed or a mimic joint");
    if (parts.size() != 1) throw InputError("", "--joints", "'" + item + "': one value for a joint");
    set(item, v, number(item, parts[0]));
  }
  return q;
}

ObjectPath readObjectPath(const std::filesystem::path& file) {
  plan::ObjectPathFile f = plan::readObjectPathFile(file);
  return {file, std::move(f.status), std::move(f.problem), std::move(f.path)};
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
            {"roadmap", in.store ? roadmapJson(scene, *in.store, in.robot ? &*in.robot : nullptr) : json(nullptr)},
            {"path", in.path ? pathJson(*in.path, metric) : json(nullptr)},
            {"robot", nullptr},
            {"view", {{"frame", in.frame}}},
            {"plan", nullptr}};
  if (in.plan && !(in.robot && in.show_robot))
    throw InputError(in.plan_file.string(), "", "a plan needs the puzzle's robot (robot.yaml, no --no-robot)");
  if (in.robot && in.show_robot) {
    Eigen::VectorXd q = in.joints.size() > 0 ? in.joints : in.robot->model->defaultVariables();
    if (in.plan) {
      data["plan"] = planJson(*in.plan, in.plan_file, *in.robot);
      q = in.plan->points.front().positions;  // the robot's one state: the plan's start
    }
    data["robot"] = robotJson(*in.robot, q, meshes);
    data["meshes"] = meshes.table();  // now with the robot's bodies
  }
  if (in.vertex >= 0) {
    if (!data["roadmap"].is_object()) throw InputError("", "--vertex", "needs a --store");
    const int n = data["roadmap"]["vertex_count"].get<int>();
    if (in.vertex >= n)
      throw InputError(
          "", "--vertex",
          std::to_string(in.vertex) + " is not a vertex of the store (" + std::to_string(n) + " vertices)");
    data["view"]["vertex"] = in.vertex;
  }
  if (!in.zone.empty()) {
    json& zones = data["roadmap"].is_object() ? data["roadmap"]["zones"] : data["roadmap"];
    if (!zones.is_object()) throw InputError("", "--zone", "needs a --store that holds zones (regrip zones build)");
    const auto slash = in.zone.find('/');
    const std::string arm = in.zone.substr(0, slash);
    const std::string grasp = slash == std::string::npos ? "" : in.zone.substr(slash + 1);
    bool found = false;
    for (const auto& a : zones["arms"]) {
      if (a["name"] != arm) continue;
      for (const auto& g : a["grasp_ids"]) found = found || g == grasp;
    }
    if (!found)
      throw InputError("", "--zone", "'" + in.zone + "' is not ARM/GRASP of an arm and grasp in the store's zones");
    zones["selected"] = {{"arm", arm}, {"grasp", grasp}};
  }
  return data;
}

}  // namespace regrip::app::viewer
