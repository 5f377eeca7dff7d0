#include "regrip/plan/plan.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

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
  r.onlyKeys({"positions", "time_from_start", "object", "holding"});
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

bool PlanPoint::operator==(const PlanPoint& o) const {
  return positions.size() == o.positions.size() && positions == o.positions && time_from_start == o.time_from_start &&
         object.p == o.object.p && object.q.coeffs() == o.object.q.coeffs() && holding == o.holding;
}

bool Plan::operator==(const Plan& o) const {
  return problem == o.problem && puzzle == o.puzzle && robot == o.robot && joint_names == o.joint_names &&
         points == o.points && segments == o.segments && summary == o.summary;
}

std::vector<std::string> jointNames(const robot::RobotModel& model) {
  std::vector<std::string> names;
  for (int v = 0; v < model.variableCount(); ++v) names.push_back(model.variableJoint(v).name);
  return names;
}

json toJson(const Plan& plan) {
  json points = json::array();
  for (const auto& p : plan.points)
    points.push_back({{"positions", std::vector<double>(p.positions.data(), p.positions.data() + p.positions.size())},
                      {"time_from_start", p.time_from_start},
                      {"object", poseToJson(p.object)},
                      {"holding", holdsJson(p.holding)}});
  json segments = json::array();
  for (const auto& s : plan.segments)
    segments.push_back({{"label", toString(s.label)}, {"arm", s.arm}, {"first", s.first}, {"last", s.last}});
  const PlanSummary& s = plan.summary;
  return {{"format", kPlanFormat},
          {"problem", plan.problem},
          {"puzzle", {{"scene", plan.puzzle.scene}, {"geometry_hash", plan.puzzle.geometry_hash}}},
          {"robot", plan.robot},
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
  r.onlyKeys({"format", "problem", "puzzle", "robot", "joint_names", "points", "segments", "summary"});
  const std::string format = r.string("format");
  if (format != kPlanFormat)
    r.fail("unsupported format '" + format + "' (this regrip reads '" + kPlanFormat + "')", "format");
  Plan plan;
  plan.problem = r.string("problem");
  {
    const Reader pz(r.at("puzzle"), file, "puzzle");
    pz.onlyKeys({"scene", "geometry_hash"});
    plan.puzzle = {pz.string("scene"), pz.string("geometry_hash")};
  }
  plan.robot = r.string("robot");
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
  REGRIP_CHECK(default_velocity > 0 && std::isfinite(default_velocity), "default_velocity must be positive");
}

std::vector<double> timeStamps(const robot::RobotModel& model, const std::vector<Eigen::VectorXd>& waypoints,
                               const TimingParams& params, double t0) {
  params.validate();
  std::vector<double> t;
  t.reserve(waypoints.size());
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    REGRIP_CHECK(waypoints[k].size() == model.variableCount(), "waypoint of another robot");
    if (k == 0) {
      t.push_back(t0);
      continue;
    }
    double dt = params.min_segment_s;  // the slowest joint decides (docs/formats.md, "Plan")
    for (int v = 0; v < model.variableCount(); ++v) {
      const double limit = model.variableJoint(v).velocity;
      const double speed = params.velocity_scale * (std::isfinite(limit) ? limit : params.default_velocity);
      dt = std::max(dt, std::abs(waypoints[k][v] - waypoints[k - 1][v]) / speed);
    }
    t.push_back(t.back() + dt);
  }
  return t;
}

}  // namespace regrip::plan
