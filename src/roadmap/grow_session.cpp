#include "regrip/roadmap/grow_session.hpp"

#include "regrip/core/error.hpp"

namespace regrip::roadmap {

int GrowQueries::count() const {
  int n = random;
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
}

const char* toString(GrowSessionStatus s) {
  switch (s) {
    case GrowSessionStatus::kCompleted:
      return "completed";
    case GrowSessionStatus::kCancelled:
      return "cancelled";
    case GrowSessionStatus::kSamplerExhausted:
      return "sampler_exhausted";
  }
  return "unknown";
}

GrowSessionResult growRoadmap(const collision::CollisionWorld& world, const GrowParams& params, Graph& graph,
                              const GrowQueries& queries, const GrowCallback& after_each,
                              const std::atomic<bool>* cancel) {
  queries.validate(world);
  RoadmapGrower grower(world, params);
  GrowSessionResult out;
  out.total = queries.count();
  auto cancelled = [&] { return cancel && cancel->load(std::memory_order_relaxed); };
  // One query: grow, then (unless cancelled meanwhile) report. False: stop.
  auto step = [&](std::string label, const Configuration& a, const Configuration& b) {
    if (cancelled()) return false;
    GrowStep s{std::move(label), out.done + 1, out.total, grower.grow(graph, a, b, cancel)};
    if (cancelled()) return false;
    ++out.done;
    if (after_each) after_each(graph, s);
    return true;
  };
  for (const auto& c : queries.chains)
    for (std::size_t k = 0; k + 1 < c.frames.size(); ++k)
      if (!step(c.name + " " + std::to_string(k) + "->" + std::to_string(k + 1), c.frames[k], c.frames[k + 1])) {
        out.status = GrowSessionStatus::kCancelled;
        return out;
      }
  if (queries.random == 0 || cancelled()) {
    if (cancelled()) out.status = GrowSessionStatus::kCancelled;
    return out;
  }
  // Made only now, after the chains: the sampler's generator is seeded from OMPL's
  // global one when it is made, so its place in the sequence is part of the result.
  ValidConfigurationSampler sampler(world, queries.sampler);
  for (int i = 0; i < queries.random; ++i) {
    if (cancelled()) {
      out.status = GrowSessionStatus::kCancelled;
      return out;
    }
    const auto a = sampler.next(), b = sampler.next();
    if (!a || !b) {
      out.status = GrowSessionStatus::kSamplerExhausted;
      return out;
    }
    if (!step("random " + std::to_string(i + 1), *a, *b)) {
      out.status = GrowSessionStatus::kCancelled;
      return out;
    }
  }
  return out;
}

}  // namespace regrip::roadmap
