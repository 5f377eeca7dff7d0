#include "regrip/roadmap/grow_session.hpp"

#include <chrono>
#include <cmath>

#include "regrip/core/error.hpp"

namespace regrip::roadmap {

std::vector<ProblemQuery> problemQueries(const scene::Puzzle& puzzle) {
  std::vector<ProblemQuery> out;
  for (const auto& p : puzzle.problems.problems) {
    ProblemQuery q{p.name, p.start, p.goal, nullptr};
    if (!p.obstacles.empty()) q.world = std::make_shared<const collision::CollisionWorld>(puzzle.worldFor(p));
    out.push_back(std::move(q));
  }
  return out;
}

int GrowQueries::count() const {
  int n = random + int(problems.size());
  for (const auto& c : chains) n += std::max(0, int(c.frames.size()) - 1);
  return n;
}

void GrowQueries::validate(const collision::CollisionWorld& world) const {
  if (random < 0) throw InputError(file, "random", "the number of random queries must be >= 0");
  for (std::size_t c = 0; c < chains.size(); ++c)
    for (std::size_t k = 0; k < chains[c].frames.size(); ++k)
      if (const auto rep = world.check(chains[c].frames[k]); !rep.valid)
        throw InputError(file, "chains[" + std::to_string(c) + "].frames[" + std::to_string(k) + "]",
                         "keyframe of chain '" + chains[c].name + "' is invalid (" + rep.hit + ")");
  if (problem_rounds < 0) throw InputError(file, "problem_rounds", "must be >= 0");
  if (!(time_s >= 0) || !std::isfinite(time_s)) throw InputError(file, "time_s", "must be a number >= 0");
  for (const auto& p : problems) {
    const collision::CollisionWorld& w = p.world ? *p.world : world;
    for (const auto& [end, X] : {std::pair{"start", p.start}, std::pair{"goal", p.goal}})
      if (const auto rep = w.check(X); !rep.valid)
        throw InputError(file, "problems." + p.name + "." + end,
                         std::string("the problem's ") + end + " is invalid (" + rep.hit + ")");
  }
}

const char* toString(GrowSessionStatus s) {
  switch (s) {
    case GrowSessionStatus::kCompleted:
      return "completed";
    case GrowSessionStatus::kCancelled:
      return "cancelled";
    case GrowSessionStatus::kSamplerExhausted:
      return "sampler_exhausted";
    case GrowSessionStatus::kTimeUp:
      return "time_up";
  }
  return "unknown";
}

GrowSessionResult growRoadmap(const collision::CollisionWorld& world, const GrowParams& params, Graph& graph,
                              const GrowQueries& queries, const GrowCallback& after_each,
                              const std::atomic<bool>* cancel) {
  queries.validate(world);
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  RoadmapGrower grower(world, params);
  GrowSessionResult out;
  out.total = queries.count();
  auto cancelled = [&] { return cancel && cancel->load(std::memory_order_relaxed); };
  auto timeUp = [&] { return queries.time_s > 0 && elapsed() >= queries.time_s; };
  auto stop = [&](GrowSessionStatus s) {
    out.status = s;
    out.seconds = elapsed();
    return out;
  };
  // One query: grow, then (unless cancelled meanwhile) report. False: stop.
  GrowResult last;
  auto step = [&](std::string label, const Configuration& a, const Configuration& b,
                  const collision::CollisionWorld* problem_world = nullptr) {
    if (cancelled()) return false;
    const double left = queries.time_s > 0 ? std::max(1e-3, queries.time_s - elapsed()) : 0;
    GrowStep s{std::move(label), out.done + 1, out.total, grower.grow(graph, a, b, cancel, problem_world, left)};
    if (cancelled()) return false;
    ++out.done;
    last = s.result;
    if (after_each) after_each(graph, s);
    return true;
  };
  for (const auto& c : queries.chains)
    for (std::size_t k = 0; k + 1 < c.frames.size(); ++k) {
      if (timeUp()) return stop(GrowSessionStatus::kTimeUp);
      if (!step(c.name + " " + std::to_string(k) + "->" + std::to_string(k + 1), c.frames[k], c.frames[k + 1]))
        return stop(GrowSessionStatus::kCancelled);
    }

  // The problems, round after round over those not yet joined. A problem joined
  // once stays joined: growth only adds vertices and edges.
  std::vector<char> joined(queries.problems.size(), 0);
  // What the roadmap joins at the end: a problem the session did not reach (time up,
  // Ctrl-C) may be joined already, by an earlier session on the same store or by the
  // growth of another problem -- asked of the roadmap, not assumed.
  auto record = [&] {
    out.joined.clear();
    out.unjoined.clear();
    for (std::size_t i = 0; i < queries.problems.size(); ++i) {
      const ProblemQuery& p = queries.problems[i];
      if (!joined[i]) joined[i] = grower.joins(graph, p.start, p.goal, p.world.get());
      (joined[i] ? out.joined : out.unjoined).push_back(p.name);
    }
  };
  for (int round = 1; round <= queries.problem_rounds; ++round) {
    bool any = false;
    for (std::size_t i = 0; i < queries.problems.size(); ++i) {
      if (joined[i]) continue;
      any = true;
      const ProblemQuery& p = queries.problems[i];
      if (timeUp()) {
        record();
        return stop(GrowSessionStatus::kTimeUp);
      }
      if (round > 1) ++out.total;  // the first round is in count()
      const std::string label = "problem " + p.name + (round > 1 ? ", round " + std::to_string(round) : "");
      if (!step(label, p.start, p.goal, p.world.get())) {
        record();
        return stop(GrowSessionStatus::kCancelled);
      }
      joined[i] = last.connected;
    }
    if (!any) break;
  }
  record();
  if (queries.random == 0 || cancelled())
    return stop(cancelled() ? GrowSessionStatus::kCancelled : GrowSessionStatus::kCompleted);
  // Made only now, after the chains and problems: the sampler's generator is seeded
  // from OMPL's global one when it is made, so its place in the sequence is part of
  // the result.
  ValidConfigurationSampler sampler(world, queries.sampler);
  for (int i = 0; i < queries.random; ++i) {
    if (cancelled()) return stop(GrowSessionStatus::kCancelled);
    if (timeUp()) return stop(GrowSessionStatus::kTimeUp);
    const auto a = sampler.next(), b = sampler.next();
    if (!a || !b) return stop(GrowSessionStatus::kSamplerExhausted);
    if (!step("random " + std::to_string(i + 1), *a, *b)) return stop(GrowSessionStatus::kCancelled);
  }
  return stop(GrowSessionStatus::kCompleted);
}

}  // namespace regrip::roadmap
