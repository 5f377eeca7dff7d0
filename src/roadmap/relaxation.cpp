#include "regrip/roadmap/relaxation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "regrip/core/error.hpp"
#include "regrip/core/interpolation.hpp"
#include "regrip/geometry/erosion.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::roadmap {

namespace {

using Clock = std::chrono::steady_clock;

double secondsLeft(Clock::time_point deadline) {
  return std::chrono::duration<double>(deadline - Clock::now()).count();
}

/// The path walked at steps of at most `step` (the motion resolution): every
/// state a motion check would visit, in order, the path's own states included.
std::vector<Configuration> densify(const Metric& metric, const std::vector<Configuration>& path, double step) {
  std::vector<Configuration> out;
  if (path.empty()) return out;
  out.push_back(path.front());
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = std::max(1, int(std::ceil(metric(path[i], path[i + 1]) / step)));
    for (int k = 1; k <= n; ++k) out.push_back(interpolate(path[i], path[i + 1], double(k) / n));
  }
  return out;
}

/// A valid path with most of its states dropped: from each kept state, the
/// farthest later state the straight motion reaches is found by galloping (1, 2,
/// 4, ... states ahead) and then bisecting -- O(log n) motion checks per kept
/// state instead of the O(n) of a linear scan, on paths of thousands of states.
/// Every kept segment is a checked valid motion (or one of the path's own).
std::vector<Configuration> compact(const collision::CollisionWorld& w, const std::vector<Configuration>& path) {
  if (path.size() <= 2) return path;
  std::vector<Configuration> out{path.front()};
  std::size_t i = 0;
  const std::size_t last = path.size() - 1;
  while (i < last) {
    std::size_t good = i + 1, step = 1;
    std::size_t bad = last + 1;  // first index known not to be reachable (none yet)
    while (true) {
      const std::size_t probe = std::min(last, i + 2 * step);
      if (probe <= good) break;
      if (!w.isMotionValid(path[i], path[probe])) {
        bad = probe;
        break;
      }
      good = probe;
      if (probe == last) break;
      step *= 2;
    }
    while (bad != last + 1 && bad - good > 1) {
      const std::size_t mid = good + (bad - good) / 2;
      (w.isMotionValid(path[i], path[mid]) ? good : bad) = mid;
    }
    out.push_back(path[good]);
    i = good;
  }
  return out;
}

}  // namespace

void RelaxationParams::validate() const {
  if (levels < 1) throw InputError("", "levels", "must be at least 1");
  if (!(wall_fraction > 0 && wall_fraction < 0.5))
    throw InputError("", "wall_fraction", "must lie in (0, 0.5): deeper erosion turns a wall inside out");
  if (!(length_fraction > 0) || !std::isfinite(length_fraction))
    throw InputError("", "length_fraction", "must be a positive number");
  if (range && (!(*range > 0) || !std::isfinite(*range))) throw InputError("", "range", "must be a positive number");
  if (solve_checks == 0) throw InputError("", "solve_checks", "must be positive");
  if (repair_checks == 0) throw InputError("", "repair_checks", "must be positive");
  if (max_window_doublings < 0 || max_window_doublings > 20)
    throw InputError("", "max_window_doublings", "must lie in [0, 20]");
  if (max_halvings < 0 || max_halvings > 10) throw InputError("", "max_halvings", "must lie in [0, 10]");
}

const char* toString(RelaxationStatus s) {
  switch (s) {
    case RelaxationStatus::kSolved:
      return "solved";
    case RelaxationStatus::kUnsolvedAtTop:
      return "unsolved at the top level";
    case RelaxationStatus::kRepairFailed:
      return "repair failed";
    case RelaxationStatus::kTimeout:
      return "timeout";
    case RelaxationStatus::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

RelaxationLadder::RelaxationLadder(const collision::CollisionWorld& world, RelaxationParams params)
    : real_(world), params_(std::move(params)) {
  params_.validate();
  const double L = world.metric().L();
  range_ = params_.range ? *params_.range : 0.02 * scene::lengthScale(L);  // 0.4 L
  auto depth = [&](const collision::Body& b) {
    return std::min(params_.wall_fraction * geometry::thinnestWall(b.shape->shape()), params_.length_fraction * L);
  };
  for (const auto& b : world.fixedBodies()) top_depths_.push_back({b.name, depth(b)});
  top_depths_.push_back({world.movable().name, depth(world.movable())});
}

RelaxationLadder::~RelaxationLadder() = default;

const collision::CollisionWorld& RelaxationLadder::worldAt(double s) const {
  REGRIP_CHECK(s >= 0 && s <= 1, "relaxation level out of [0, 1]");
  if (s == 0) return real_;
  auto& w = worlds_[s];
  if (w) return *w;
  w = std::make_unique<collision::CollisionWorld>(real_.metric(), real_.resolution());
  std::size_t i = 0;
  for (const auto& b : real_.fixedBodies())
    w->addFixed(b.name, geometry::erodedShape(b.shape->shape(), s * top_depths_[i++].second), b.X_WB, b.is_obstacle);
  w->setMovable(real_.movable().name, geometry::erodedShape(real_.movable().shape->shape(), s * top_depths_[i].second));
  for (const auto& name : real_.allowedCollisions()) w->allowCollision(name);
  w->setWorkspace(real_.workspaceMin(), real_.workspaceMax());
  return *w;
}

double RelaxationLadder::depthAtTop(const std::string& name) const {
  for (const auto& [n, d] : top_depths_)
    if (n == name) return d;
  REGRIP_CHECK(false, "no body named '" + name + "'");
  return 0;
}

bool RelaxationLadder::tighten(double level, std::vector<Configuration>& path, int& repairs, double time_s,
                               const std::atomic<bool>* cancel) const {
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(time_s));
  const collision::CollisionWorld& w = worldAt(level);
  const std::vector<Configuration> dense = densify(w.metric(), path, w.resolution());
  const std::size_t n = dense.size();
  std::vector<char> valid(n);
  for (std::size_t i = 0; i < n; ++i) valid[i] = w.isValid(dense[i]);
  if (!valid.front() || !valid.back()) return false;  // the endpoints are the query's: never repaired

  std::vector<Configuration> out;  // valid at level k, consecutive states within the resolution or checked motions
  out.reserve(n);
  std::size_t i = 0;
  while (i < n) {
    if (valid[i]) {
      out.push_back(dense[i++]);
      continue;
    }
    std::size_t j = i;
    while (!valid[j + 1]) ++j;  // valid.back() holds: the run ends before n - 1
    bool repaired = false;
    for (int d = 1; d <= params_.max_window_doublings && !repaired; ++d) {
      if (cancel && cancel->load(std::memory_order_relaxed)) return false;
      const double left = secondsLeft(deadline);
      if (left <= 0) return false;
      const std::size_t w_steps = std::size_t(1) << d;
      // Back off w_steps states of what is already valid (never past the start), and
      // forward to the first valid dense state w_steps beyond the run.
      const std::size_t back = std::min(w_steps, out.size() - 1);
      std::size_t b = std::min(n - 1, j + w_steps);
      while (!valid[b]) ++b;
      const Configuration a = out[out.size() - 1 - back];
      const OmplRun run = runOmplPlanner(w, a, dense[b],
                                         OmplRunOptions{.planner = params_.planner,
                                                        .time_s = left,
                                                        .checks = params_.repair_checks * std::uint64_t(d),
                                                        .range = range_,
                                                        .cancel = cancel});
      ++repairs;
      if (!run.solved) continue;
      out.resize(out.size() - back);  // out.back() is now a == run.path.front()
      out.insert(out.end(), run.path.begin() + 1, run.path.end());
      i = b + 1;
      repaired = true;
    }
    if (!repaired) return false;
  }
  path = std::move(out);
  return true;
}

RelaxationRun RelaxationLadder::plan(const Configuration& start, const Configuration& goal, double time_s,
                                     const std::atomic<bool>* cancel, const RelaxationProgressFn& progress) const {
  const auto t0 = Clock::now();
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(time_s));
  auto checksSoFar = [&] {
    std::uint64_t n = real_.stateChecks();
    for (const auto& [s, w] : worlds_) n += w->stateChecks();
    return n;
  };
  const std::uint64_t checks0 = checksSoFar();
  RelaxationRun run;
  auto finish = [&](RelaxationStatus s) {
    run.status = s;
    run.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    run.state_checks = checksSoFar() - checks0;
    if (s != RelaxationStatus::kSolved) run.path.clear();
    return run;
  };
  auto stopped = [&] {
    if (cancel && cancel->load(std::memory_order_relaxed)) return RelaxationStatus::kCancelled;
    return secondsLeft(deadline) <= 0 ? RelaxationStatus::kTimeout : RelaxationStatus::kSolved;
  };
  const int top = params_.levels;
  const OmplRun first = runOmplPlanner(worldAt(1.0), start, goal,
                                       OmplRunOptions{.planner = params_.planner,
                                                      .time_s = std::max(1e-3, secondsLeft(deadline)),
                                                      .checks = params_.solve_checks,
                                                      .range = range_,
                                                      .cancel = cancel});
  run.level = levelValue(top);
  if (!first.solved) {
    const auto why = stopped();
    return finish(why == RelaxationStatus::kSolved ? RelaxationStatus::kUnsolvedAtTop : why);
  }
  run.path = first.path;
  auto report = [&] {
    if (progress) progress({run.level, run.repairs, std::chrono::duration<double>(Clock::now() - t0).count()});
  };
  report();
  // Down the levels; a step that fails is halved, up to max_halvings deep: the
  // stack holds the levels still to reach, the nearest on top.
  std::vector<std::pair<double, int>> todo;  // (level, halvings that led to it)
  for (int k = 0; k < top; ++k) todo.push_back({levelValue(k), 0});
  while (!todo.empty()) {
    const auto [target, depth] = todo.back();
    if (tighten(target, run.path, run.repairs, std::max(1e-3, secondsLeft(deadline)), cancel)) {
      run.level = target;
      todo.pop_back();
      report();
      continue;
    }
    const auto why = stopped();
    if (why != RelaxationStatus::kSolved) return finish(why);
    if (depth >= params_.max_halvings) return finish(RelaxationStatus::kRepairFailed);
    todo.back().second = depth + 1;
    todo.push_back({(run.level + target) / 2, depth + 1});
  }
  run.path = compact(real_, run.path);
  return finish(RelaxationStatus::kSolved);
}

}  // namespace regrip::roadmap
