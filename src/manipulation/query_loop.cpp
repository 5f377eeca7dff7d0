#include "regrip/manipulation/query_loop.hpp"

#include <cmath>

#include "regrip/core/error.hpp"

namespace regrip::manipulation {

const char* toString(QueryStatus s) {
  switch (s) {
    case QueryStatus::kSolved:
      return "solved";
    case QueryStatus::kNoObjectPath:
      return "no_object_path";
    case QueryStatus::kPathsSpent:
      return "object_paths_spent";
    case QueryStatus::kTimeBudget:
      return "time_budget";
  }
  return "?";
}

void QueryLoopParams::validate() const {
  search.validate();
  if (max_object_paths < 1) throw InputError("", "max_object_paths", "must be at least 1");
  if (!(time_budget_s > 0) || !std::isfinite(time_budget_s))
    throw InputError("", "time_budget_s", "must be a positive number");
  if (unbump_points < 0) throw InputError("", "unbump_points", "must be >= 0");
}

namespace {

bool samePath(const std::vector<Configuration>& a, const std::vector<Configuration>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if ((a[i].p - b[i].p).norm() > 1e-12 || std::abs(std::abs(a[i].q.dot(b[i].q)) - 1.0) > 1e-12) return false;
  return true;
}

/// "12 out of reach, 3 collision, 1 feasible": why grasps were refused.
std::string verdictSummary(const std::array<int, kGraspVerdicts>& v) {
  std::string out;
  for (int i = 0; i < kGraspVerdicts; ++i)
    if (v[i]) out += (out.empty() ? "" : ", ") + std::to_string(v[i]) + " " + toString(GraspVerdict(i));
  return out.empty() ? "none" : out;
}

/// Searches and extracts on one path until solved or out of dead ends.
PathAttempt followOnePath(QueryWorld& world, const std::vector<Configuration>& path, const QueryLoopParams& params,
                          std::vector<Hold>& holds, std::string& why) {
  PathAttempt att;
  SearchModel& model = world.searchModel(path);
  att.length = model.pathLength();
  const DeadEndFn bump = [&](double s) { world.bump(path, s, +1.0); };
  while (att.dead_ends < params.search.max_dead_ends) {
    // The dead ends of earlier searches on this path count against its limit.
    SearchParams sp = params.search;
    sp.max_dead_ends = params.search.max_dead_ends - att.dead_ends;
    double t = world.elapsed();
    SearchResult r = searchGraspSequence(model, sp, bump);
    att.search_s += world.elapsed() - t;
    ++att.searches;
    att.search = r.status;
    att.grasps_tested += r.stats.grasps_tested;
    att.dead_ends += r.stats.dead_ends;
    for (int v = 0; v < kGraspVerdicts; ++v) att.verdicts[v] += r.stats.verdicts[v];
    att.dead_end_at.insert(att.dead_end_at.end(), r.dead_ends.begin(), r.dead_ends.end());
    if (!r.complete()) {
      why = std::string("grasp search: ") + toString(r.status) + " after " + std::to_string(att.dead_ends) +
            " dead end(s); grasp checks: " + verdictSummary(att.verdicts);
      return att;
    }
    t = world.elapsed();
    const ExtractOutcome ex = world.extract(r.holds);
    att.extraction_s += world.elapsed() - t;
    if (ex.ok) {
      att.solved = true;
      att.switches = r.switches();
      holds = std::move(r.holds);
      return att;
    }
    // A switch extraction cannot carry out is a dead end there (III-D's rule, applied
    // to what the search could not see): bump, refuse that grasp there, search again.
    REGRIP_CHECK(ex.hold >= 0 && ex.hold < int(r.holds.size()), "extraction failed at no hold");
    const Hold& h = r.holds[ex.hold];
    ++att.extraction_failures;
    ++att.dead_ends;
    world.bump(path, h.from, +1.0);
    att.dead_end_at.push_back(h.from);
    world.exclude(h.arm, h.grasp, h.from);
    why = "plan extraction: " + ex.why;
  }
  return att;
}

}  // namespace

QueryOutcome runQuery(QueryWorld& world, const QueryLoopParams& params) {
  params.validate();
  QueryOutcome out;
  std::string why = "no object path tried";
  std::vector<std::vector<Configuration>> tried;
  for (int k = 0; k < params.max_object_paths; ++k) {
    if (world.elapsed() > params.time_budget_s) {
      out.status = QueryStatus::kTimeBudget;
      out.reason = "time budget spent after " + std::to_string(k) + " object path(s); last: " + why;
      return out;
    }
    const double t = world.elapsed();
    ObjectPathCandidate cand = world.planObjectPath();
    const double object_s = world.elapsed() - t;
    if (cand.path.empty()) {
      out.status = k == 0 ? QueryStatus::kNoObjectPath : QueryStatus::kPathsSpent;
      out.reason = "no object path: " + cand.why_none + (k == 0 ? "" : "; before that: " + why);
      return out;
    }
    // The search is deterministic: the same path would end the same way again.
    for (const auto& t : tried)
      if (samePath(t, cand.path)) {
        out.status = QueryStatus::kPathsSpent;
        out.reason = "the object planner gave the same path again after " + std::to_string(k) +
                     " path(s): the cost bumps found no other route on this roadmap; last: " + why;
        return out;
      }
    tried.push_back(cand.path);
    std::vector<Hold> holds;
    PathAttempt att = followOnePath(world, cand.path, params, holds, why);
    att.object_s = object_s;
    out.attempts.push_back(att);
    if (att.solved) {
      // Reward the followed path (III-D): unbumps at evenly spaced points, not
      // assumed to be roadmap vertices.
      for (int i = 0; i < params.unbump_points; ++i)
        world.bump(cand.path, att.length * (i + 0.5) / params.unbump_points, -1.0);
      out.status = QueryStatus::kSolved;
      out.holds = std::move(holds);
      out.path = std::move(cand.path);
      return out;
    }
  }
  out.status = QueryStatus::kPathsSpent;
  out.reason = std::to_string(params.max_object_paths) + " object path(s) tried, none followed; last: " + why;
  return out;
}

}  // namespace regrip::manipulation
