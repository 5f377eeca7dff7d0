#include "regrip/plan/plan.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <utility>

#include "regrip/core/error.hpp"
#include "regrip/plan/object_path_file.hpp"

namespace regrip::plan {

using nlohmann::json;

namespace {

constexpr const char* kLabels[] = {"transit", "approach", "grasp", "transfer", "handoff", "release", "retreat", "park"};

// A strict reader of one JSON object: every access names its field, unknown keys
// are refused (as the YAML readers do, docs/formats.md).
class Reader {
 public:
  Reader(const json& j, std::string file, std::string field) : j_(j), file_(std::move(file)), field_(std::move(field)) {
    if (!j_.is_object()) fail("must be a JSON object");
  }
  [[noreturn]] void fail(const std::string& what, const std::string& sub = "") const {
    throw InputError(file_, sub.empty() ? field_ : path(sub), what);
  }
  std::string path(const std::string& key) const { return field_.empty() ? key : field_ + "." + key; }
  void onlyKeys(std::initializer_list<const char*> keys) const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return it.key() == k; }))
        fail("unknown key", it.key());
  }
  const json& at(const std::string& key) const {
    if (!j_.contains(key)) fail("missing", key);
    return j_[key];
  }
  std::string string(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_string()) fail("must be a string", key);
    return v.get<std::string>();
  }
  double number(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail("must be a finite number", key);
    return v.get<double>();
  }
  int count(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 1000000000)
      fail("must be a non-negative integer", key);
    return int(v.get<long long>());
  }
  const json& array(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_array()) fail("must be a list", key);
    return v;
  }
  const std::string& file() const { return file_; }

 private:
  const json& j_;
  std::string file_, field_;
};

json holdsJson(const std::vector<Hold>& holds) {
  json j = json::array();
  for (const auto& h : holds) j.push_back({{"arm", h.arm}, {"grasp", h.grasp}});
  return j;
}

PlanPoint readPoint(const json& j, const std::string& file, const std::string& field, std::size_t joints) {
  const Reader r(j, file, field);
  r.onlyKeys({"positions", "velocities", "time_from_start", "object", "holding"});
  PlanPoint p;
  const json& q = r.array("positions");
  if (q.size() != joints)
    r.fail("has " + std::to_string(q.size()) + " values for " + std::to_string(joints) + " joint_names", "positions");
  p.positions.resize(Eigen::Index(joints));
  for (std::size_t k = 0; k < joints; ++k) {
    if (!q[k].is_number() || !std::isfinite(q[k].get<double>()))
      r.fail("must be a finite number", "positions[" + std::to_string(k) + "]");
    p.positions[Eigen::Index(k)] = q[k].get<double>();
  }
  p.velocities = Eigen::VectorXd::Zero(Eigen::Index(joints));  // absent: at rest
  if (j.contains("velocities")) {
    const json& v = r.array("velocities");
    if (v.size() != joints)
      r.fail("has " + std::to_string(v.size()) + " values for " + std::to_string(joints) + " joint_names",
             "velocities");
    for (std::size_t k = 0; k < joints; ++k) {
      if (!v[k].is_number() || !std::isfinite(v[k].get<double>()))
        r.fail("must be a finite number", "velocities[" + std::to_string(k) + "]");
      p.velocities[Eigen::Index(k)] = v[k].get<double>();
    }
  }
  p.time_from_start = r.number("time_from_start");
  p.object = poseFromJson(r.at("object"), file, r.path("object"));
  const json& holds = r.array("holding");
  std::set<std::string> arms;
  for (std::size_t k = 0; k < holds.size(); ++k) {
    const Reader h(holds[k], file, r.path("holding[" + std::to_string(k) + "]"));
    h.onlyKeys({"arm", "grasp"});
    p.holding.push_back({h.string("arm"), h.string("grasp")});
    if (!arms.insert(p.holding.back().arm).second) h.fail("arm '" + p.holding.back().arm + "' holds twice", "arm");
  }
  return p;
}

// Writes `content` next to `file`, then renames it over `file`.
void writeFileAtomic(const std::filesystem::path& file, const std::string& content) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(file.string(), "", "cannot write the plan file");
    out << content;
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw InputError(file.string(), "", "cannot write the plan file");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(file.string(), "", "cannot write the plan file: " + ec.message());
  }
}

}  // namespace

const char* toString(SegmentLabel label) { return kLabels[int(label)]; }

std::optional<SegmentLabel> segmentLabelFromString(const std::string& name) {
  for (int i = 0; i < int(std::size(kLabels)); ++i)
    if (name == kLabels[i]) return SegmentLabel(i);
  return std::nullopt;
}

namespace {
// A point's velocities, zeros (at rest) when it has none.
Eigen::VectorXd velocitiesOf(const PlanPoint& p) {
  return p.velocities.size() == p.positions.size() ? p.velocities : Eigen::VectorXd::Zero(p.positions.size());
}
}  // namespace

bool PlanPoint::operator==(const PlanPoint& o) const {
  return positions.size() == o.positions.size() && positions == o.positions && velocitiesOf(*this) == velocitiesOf(o) &&
         time_from_start == o.time_from_start && object.p == o.object.p && object.q.coeffs() == o.object.q.coeffs() &&
         holding == o.holding;
}

namespace {
bool samePose(const Configuration& a, const Configuration& b) { return a.p == b.p && a.q.coeffs() == b.q.coeffs(); }
}  // namespace

bool RobotIdentity::operator==(const RobotIdentity& o) const {
  return name == o.name && description_hash == o.description_hash && samePose(base_pose, o.base_pose) &&
         robot_file == o.robot_file;
}

bool PlanGrasp::operator==(const PlanGrasp& o) const {
  return arm == o.arm && id == o.id && samePose(X_OT, o.X_OT) && opening == o.opening &&
         pre_grasp_opening == o.pre_grasp_opening;
}

bool Plan::operator==(const Plan& o) const {
  return problem == o.problem && puzzle == o.puzzle && robot == o.robot && grasps == o.grasps &&
         grasp_set_hash == o.grasp_set_hash && joint_names == o.joint_names && points == o.points &&
         segments == o.segments && summary == o.summary;
}

std::vector<std::string> jointNames(const robot::RobotModel& model) {
  std::vector<std::string> names;
  for (int v = 0; v < model.variableCount(); ++v) names.push_back(model.variableJoint(v).name);
  return names;
}

json toJson(const PuzzleIdentity& puzzle) {
  return {{"scene", puzzle.scene}, {"geometry_hash", puzzle.geometry_hash}, {"problem_hash", puzzle.problem_hash}};
}

json toJson(const RobotIdentity& robot) {
  return {{"name", robot.name},
          {"description_hash", robot.description_hash},
          {"base_pose", poseToJson(robot.base_pose)},
          {"robot_file", robot.robot_file}};
}

json toJson(const PlanGrasp& grasp) {
  return {{"arm", grasp.arm},
          {"id", grasp.id},
          {"X_OT", poseToJson(grasp.X_OT)},
          {"opening", grasp.opening},
          {"pre_grasp_opening", grasp.pre_grasp_opening}};
}

json toJson(const Plan& plan) {
  json points = json::array();
  for (const auto& p : plan.points) {
    const Eigen::VectorXd v = velocitiesOf(p);
    points.push_back({{"positions", std::vector<double>(p.positions.data(), p.positions.data() + p.positions.size())},
                      {"velocities", std::vector<double>(v.data(), v.data() + v.size())},
                      {"time_from_start", p.time_from_start},
                      {"object", poseToJson(p.object)},
                      {"holding", holdsJson(p.holding)}});
  }
  json segments = json::array();
  for (const auto& s : plan.segments)
    segments.push_back({{"label", toString(s.label)}, {"arm", s.arm}, {"first", s.first}, {"last", s.last}});
  json grasps = json::array();
  for (const auto& g : plan.grasps) grasps.push_back(toJson(g));
  const PlanSummary& s = plan.summary;
  return {{"format", kPlanFormat},
          {"problem", plan.problem},
          {"puzzle", toJson(plan.puzzle)},
          {"robot", toJson(plan.robot)},
          {"grasps", grasps},
          {"grasp_set_hash", plan.grasp_set_hash},
          {"joint_names", plan.joint_names},
          {"points", points},
          {"segments", segments},
          {"summary",
           {{"status", s.status},
            {"puzzle_plan_s", s.puzzle_plan_s},
            {"grasp_selection_s", s.grasp_selection_s},
            {"plan_extraction_s", s.plan_extraction_s},
            {"grasp_switches", s.grasp_switches},
            {"object_paths_tried", s.object_paths_tried},
            {"dead_ends", s.dead_ends},
            {"grasps_tested", s.grasps_tested}}}};
}

Plan planFromJson(const json& j, const std::string& file) {
  const Reader r(j, file, "");
  // The format first: a regrip-plan/1 file has other keys, and what to do about it
  // is to solve again, not to add them.
  const std::string format = r.string("format");
  if (format == "regrip-plan/1")
    r.fail(std::string("is regrip-plan/1, which names grasps by id only and gives no robot placement; this regrip "
                       "reads '") +
               kPlanFormat + "': run `regrip solve` again to write the plan",
           "format");
  if (format != kPlanFormat)
    r.fail("unsupported format '" + format + "' (this regrip reads '" + kPlanFormat + "')", "format");
  r.onlyKeys({"format", "problem", "puzzle", "robot", "grasps", "grasp_set_hash", "joint_names", "points", "segments",
              "summary"});
  Plan plan;
  plan.problem = r.string("problem");
  {
    const Reader pz(r.at("puzzle"), file, "puzzle");
    pz.onlyKeys({"scene", "geometry_hash", "problem_hash"});
    plan.puzzle = {pz.string("scene"), pz.string("geometry_hash"), pz.string("problem_hash")};
  }
  {
    const Reader rb(r.at("robot"), file, "robot");
    rb.onlyKeys({"name", "description_hash", "base_pose", "robot_file"});
    plan.robot = {rb.string("name"), rb.string("description_hash"),
                  poseFromJson(rb.at("base_pose"), file, "robot.base_pose"), rb.string("robot_file")};
  }
  const json& grasps = r.array("grasps");
  std::set<std::pair<std::string, std::string>> listed;  // (arm, id)
  for (std::size_t k = 0; k < grasps.size(); ++k) {
    const Reader g(grasps[k], file, "grasps[" + std::to_string(k) + "]");
    g.onlyKeys({"arm", "id", "X_OT", "opening", "pre_grasp_opening"});
    plan.grasps.push_back({g.string("arm"), g.string("id"), poseFromJson(g.at("X_OT"), file, g.path("X_OT")),
                           g.number("opening"), g.number("pre_grasp_opening")});
    const PlanGrasp& pg = plan.grasps.back();
    if (!listed.insert({pg.arm, pg.id}).second) g.fail("grasp '" + pg.id + "' of arm '" + pg.arm + "' is listed twice");
  }
  plan.grasp_set_hash = r.string("grasp_set_hash");
  const json& names = r.array("joint_names");
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (!names[k].is_string()) r.fail("must be a string", "joint_names[" + std::to_string(k) + "]");
    plan.joint_names.push_back(names[k].get<std::string>());
  }
  const json& points = r.array("points");
  if (points.empty()) r.fail("is empty", "points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string field = "points[" + std::to_string(i) + "]";
    plan.points.push_back(readPoint(points[i], file, field, plan.joint_names.size()));
    // Self-contained: every grasp held is one the plan carries.
    const auto& holding = plan.points.back().holding;
    for (std::size_t k = 0; k < holding.size(); ++k)
      if (!listed.count({holding[k].arm, holding[k].grasp}))
        throw InputError(file, field + ".holding[" + std::to_string(k) + "].grasp",
                         "grasp '" + holding[k].grasp + "' of arm '" + holding[k].arm + "' is not in `grasps`");
    if (i > 0 && plan.points[i].time_from_start < plan.points[i - 1].time_from_start)
      throw InputError(file, field + ".time_from_start", "decreases (time stamps must not decrease)");
  }
  const json& segments = r.array("segments");
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Reader s(segments[k], file, "segments[" + std::to_string(k) + "]");
    s.onlyKeys({"label", "arm", "first", "last"});
    const auto label = segmentLabelFromString(s.string("label"));
    if (!label) s.fail("unknown label '" + s.string("label") + "'", "label");
    Segment seg{*label, s.string("arm"), s.count("first"), s.count("last")};
    if (seg.first > seg.last || seg.last >= int(plan.points.size()))
      s.fail("must satisfy first <= last < " + std::to_string(plan.points.size()) + " (the number of points)", "last");
    plan.segments.push_back(seg);
  }
  const Reader sm(r.at("summary"), file, "summary");
  sm.onlyKeys({"status", "puzzle_plan_s", "grasp_selection_s", "plan_extraction_s", "grasp_switches",
               "object_paths_tried", "dead_ends", "grasps_tested"});
  PlanSummary& s = plan.summary;
  s.status = sm.string("status");
  s.puzzle_plan_s = sm.number("puzzle_plan_s");
  s.grasp_selection_s = sm.number("grasp_selection_s");
  s.plan_extraction_s = sm.number("plan_extraction_s");
  s.grasp_switches = sm.count("grasp_switches");
  s.object_paths_tried = sm.count("object_paths_tried");
  s.dead_ends = sm.count("dead_ends");
  s.grasps_tested = sm.count("grasps_tested");
  return plan;
}

void writePlan(const Plan& plan, const std::filesystem::path& file) {
  writeFileAtomic(file, toJson(plan).dump(1) + "\n");
}

Plan readPlan(const std::filesystem::path& file) {
  const std::string f = file.string();
  std::ifstream in(file);
  if (!in) throw InputError(f, "", "cannot open the plan file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(f, "", std::string("not valid JSON (truncated?): ") + e.what());
  }
  return planFromJson(j, f);
}

void TimingParams::validate() const {
  REGRIP_CHECK(min_segment_s > 0 && std::isfinite(min_segment_s), "min_segment_s must be positive");
  REGRIP_CHECK(velocity_scale > 0 && velocity_scale <= 1, "velocity_scale must be in (0, 1]");
  REGRIP_CHECK(acceleration_scale > 0 && acceleration_scale <= 1, "acceleration_scale must be in (0, 1]");
  REGRIP_CHECK(collinear_tolerance >= 0 && collinear_tolerance < 1, "collinear_tolerance must be in [0, 1)");
}

VariableLimits variableLimits(const robot::RobotModel& model) {
  const int n = model.variableCount();
  VariableLimits L{std::vector<double>(n, std::numeric_limits<double>::infinity()),
                   std::vector<double>(n, std::numeric_limits<double>::infinity())};
  for (const auto& J : model.joints()) {
    if (J.type == robot::JointType::kFixed) continue;
    const int v = J.variable >= 0 ? J.variable : J.mimic;
    if (v < 0) continue;
    const double m = J.variable >= 0 ? 1.0 : std::abs(J.mimic_multiplier);
    if (!(m > 0)) continue;
    L.velocity[v] = std::min(L.velocity[v], J.velocity / m);
    L.acceleration[v] = std::min(L.acceleration[v], J.acceleration / m);
  }
  return L;
}

Timing timeTrajectory(const robot::RobotModel& model, const std::vector<Eigen::VectorXd>& waypoints,
                      const TimingParams& params, double t0) {
  params.validate();
  const int nv = model.variableCount();
  for (const auto& w : waypoints) REGRIP_CHECK(w.size() == nv, "waypoint of another robot");
  const VariableLimits lim = variableLimits(model);
  const std::size_t n = waypoints.size();
  Timing out{std::vector<double>(n, t0), std::vector<Eigen::VectorXd>(n, Eigen::VectorXd::Zero(nv))};
  if (n < 2) return out;
  std::vector<double> dt(n - 1, params.min_segment_s);
  std::size_t k = 0;  // first segment of the current run
  while (k + 1 < n) {
    const Eigen::VectorXd d0 = waypoints[k + 1] - waypoints[k];
    const double l0 = d0.norm();
    if (!(l0 > 0)) {  // a pause: its own run, at rest
      ++k;
      continue;
    }
    // The run: every following segment in the same direction.
    std::size_t e = k + 1;  // one past its last segment
    while (e + 1 < n) {
      const Eigen::VectorXd d = waypoints[e + 1] - waypoints[e];
      const double l = d.norm();
      if (!(l > 0) || d.dot(d0) < (1 - params.collinear_tolerance) * l * l0) break;
      ++e;
    }
    const Eigen::VectorXd u = (waypoints[e] - waypoints[k]).normalized();
    // Speed and acceleration limits along the run's unit direction u.
    double V = std::numeric_limits<double>::infinity(), A = V;
    for (int v = 0; v < nv; ++v)
      if (std::abs(u[v]) > 0) {
        V = std::min(V, params.velocity_scale * lim.velocity[v] / std::abs(u[v]));
        A = std::min(A, params.acceleration_scale * lim.acceleration[v] / std::abs(u[v]));
      }
    const std::size_t m = e - k;  // segments in the run
    std::vector<double> len(m), speed(m + 1, 0.0);
    for (std::size_t i = 0; i < m; ++i) len[i] = (waypoints[k + i + 1] - waypoints[k + i]).norm();
    if (m == 1) {
      // From rest to rest in one segment: the smooth step 3t^2 - 2t^3 peaks at 1.5x
      // the mean speed and 6 L / T^2 in acceleration.
      dt[k] = std::max({1.5 * len[0] / V, std::sqrt(6 * len[0] / A), params.min_segment_s});
    } else {
      // The fastest profile within V and A: forward from rest, backward to rest.
      for (std::size_t i = 1; i < m; ++i) speed[i] = std::min(V, std::sqrt(speed[i - 1] * speed[i - 1] + 2 * A * len[i - 1]));
      for (std::size_t i = m - 1; i >= 1; --i)
        speed[i] = std::min(speed[i], std::sqrt(speed[i + 1] * speed[i + 1] + 2 * A * len[i]));
      // Constant acceleration between points: the segment takes its length over the mean speed.
      for (std::size_t i = 0; i < m; ++i) dt[k + i] = 2 * len[i] / (speed[i] + speed[i + 1]);
      for (std::size_t i = 1; i < m; ++i) out.velocity[k + i] = speed[i] * u;
    }
    k = e;
  }
  for (std::size_t i = 1; i < n; ++i) out.time[i] = out.time[i - 1] + dt[i - 1];
  return out;
}

}  // namespace regrip::plan
