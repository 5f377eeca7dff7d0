#include "regrip/manipulation/query_loop.hpp"

#include <tbb/parallel_for.h>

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
  if (parallel_paths < 1) throw InputError("", "parallel_paths", "must be at least 1");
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
/// A search already made (a parallel round): its result, its time, and where its dead ends are.
struct FirstSearch {
  SearchResult result;
  double seconds = 0;
};

PathAttempt followOnePath(QueryWorld& world, const std::vector<Configuration>& path, const QueryLoopParams& params,
                          std::vector<Hold>& holds, std::string& why, FirstSearch* first = nullptr) {
  PathAttempt att;
  SearchModel& model = world.searchModel(path);
  att.length = model.pathLength();
  const DeadEndFn bump = [&](double s) { world.bump(path, s, +1.0); };
  while (att.dead_ends < params.search.max_dead_ends) {
    // The dead ends of earlier searches on this path count against its limit.
    SearchParams sp = params.search;
    sp.max_dead_ends = params.search.max_dead_ends - att.dead_ends;
    double t = world.elapsed();
    SearchResult r;
    if (first) {  // searched already, its dead ends bumped by the caller
      r = std::move(first->result);
      att.search_s += first->seconds;
      first = nullptr;
    } else {
      r = searchGraspSequence(model, sp, bump);
      att.search_s += world.elapsed() - t;
    }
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
    const ExtractOutcome ex = world.extract(path, r.holds);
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
    world.exclude(path, h.arm, h.grasp, h.from);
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
    // This round's paths: the planner's, and (parallel_paths > 1) alternatives to it.
    std::vector<ObjectPathCandidate> round{std::move(cand)};
    const int room = std::min(params.parallel_paths, params.max_object_paths - k) - 1;
    if (room > 0)
      for (auto& alt : world.planAlternatives(round.front().path, room)) {
        bool seen = alt.path.empty();
        for (const auto& t : tried) seen = seen || samePath(t, alt.path);
        if (seen) continue;
        tried.push_back(alt.path);
        round.push_back(std::move(alt));
      }
    const double round_object_s = world.elapsed() - t;
    std::vector<FirstSearch> first(round.size());
    if (round.size() > 1) {
      // Searched at once, each on its own model; the dead ends are only recorded
      // here and bumped below, in path order, so the costs do not depend on the schedule.
      std::vector<SearchModel*> models;
      for (const auto& c : round) models.push_back(&world.searchModel(c.path));
      tbb::parallel_for(std::size_t(0), round.size(), [&](std::size_t i) {
        const double t0 = world.elapsed();
        first[i].result = searchGraspSequence(*models[i], params.search);
        first[i].seconds = world.elapsed() - t0;
      });
    }
    for (std::size_t i = 0; i < round.size(); ++i) {
      if (round.size() > 1)
        for (double s : first[i].result.dead_ends) world.bump(round[i].path, s, +1.0);
      std::vector<Hold> holds;
      PathAttempt att = followOnePath(world, round[i].path, params, holds, why, round.size() > 1 ? &first[i] : nullptr);
      att.object_s = i == 0 ? round_object_s : 0.0;  // the round's planning, counted once
      out.attempts.push_back(att);
      if (att.solved) {
        // Reward the followed path (III-D): unbumps at evenly spaced points, not
        // assumed to be roadmap vertices.
        for (int u = 0; u < params.unbump_points; ++u)
          world.bump(round[i].path, att.length * (u + 0.5) / params.unbump_points, -1.0);
        out.status = QueryStatus::kSolved;
        out.holds = std::move(holds);
        out.path = std::move(round[i].path);
        return out;
      }
    }
    k += int(round.size()) - 1;
  }
  out.status = QueryStatus::kPathsSpent;
  out.reason = std::to_string(params.max_object_paths) + " object path(s) tried, none followed; last: " + why;
  return out;
}

}  // namespace regrip::manipulation
