// regrip bench grasps: how zones and grasp selection scale with the number of
// grasps, and what a second thread gives (docs/benchmarks.md, "Scaling with the
// number of grasps" and "Threads"). Per size, a generated ring grasp set
// (grasps/ring_grasps.hpp) with its own store in the user cache (the puzzle's
// roadmap copied, zones of that set), so the puzzle's own store is never touched.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>
#include <tuple>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "regrip/core/error.hpp"
#include "regrip/grasps/ring_grasps.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/grasps/zone_store.hpp"
#include "regrip/grasps/zones.hpp"
#include "regrip/manipulation/solve.hpp"
#include "regrip/manipulation/store_setup.hpp"
#include "regrip/ompl_support/seed.hpp"
#include "regrip/roadmap/learned_costs.hpp"
#include "regrip/roadmap/store.hpp"

namespace regrip::app {

namespace {

using Clock = std::chrono::steady_clock;

struct BenchGraspsOptions {
  std::string puzzle;
  std::vector<int> sizes{24, 96, 384};
  std::vector<int> threads{1};
  std::vector<std::string> problems{"change", "flip", "dhook"};
  std::vector<std::string> ms{"8", "all"};
  int runs = 3, zone_threads = 0;
  double time_s = 120;
  bool json = false, reuse_zones = false;
};

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// {"mean", "sd"} (sample sd) of `v`.
nlohmann::json meanSd(const std::vector<double>& v) {
  double mean = 0, q = 0;
  for (double x : v) mean += x / double(v.size());
  for (double x : v) q += (x - mean) * (x - mean);
  return {{"mean", mean}, {"sd", v.size() > 1 ? std::sqrt(q / double(v.size() - 1)) : 0.0}};
}

/// Zone records in (vertex, arm, grasp) order, for a comparison bit for bit.
std::vector<roadmap::ZoneRecord> sorted(std::vector<roadmap::ZoneRecord> r) {
  std::sort(r.begin(), r.end(), [](const auto& a, const auto& b) {
    return std::tie(a.vertex, a.arm, a.grasp) < std::tie(b.vertex, b.arm, b.grasp);
  });
  return r;
}
bool sameBits(const std::vector<roadmap::ZoneRecord>& a, const std::vector<roadmap::ZoneRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].vertex != b[i].vertex || a[i].arm != b[i].arm || a[i].grasp != b[i].grasp ||
        std::memcmp(&a[i].length, &b[i].length, sizeof(double)) != 0)
      return false;
  return true;
}

/// What one solve gave, to compare across thread counts.
struct RunOutcome {
  bool solved = false;
  std::vector<std::tuple<int, int, double, double>> holds;
  std::vector<plan::PlanPoint> points;
  bool operator==(const RunOutcome& o) const { return solved == o.solved && holds == o.holds && points == o.points; }
};

/// The grasp set of `per_arm` grasps per arm, written into the user cache and read
/// back as every command reads a --grasps file.
grasps::PuzzleRobot robotWithRingSet(const scene::Puzzle& pz, int per_arm, std::filesystem::path& file) {
  grasps::PuzzleRobot robot = grasps::loadPuzzleRobot(pz);
  grasps::RingGraspParams p = grasps::ringGraspParamsFor(pz);
  p.arms.clear();
  for (const auto& arm : robot.model->arms()) p.arms.push_back(arm.name);
  p = grasps::ringGraspsPerArm(p, per_arm);
  file = manipulation::defaultStorePath(pz).parent_path() /
         (pz.scene.name + "-ring-" + std::to_string(per_arm) + "-per-arm.yaml");
  grasps::writeGraspSet(grasps::makeRingGraspSet(p), file,
                        "regrip bench grasps: " + std::to_string(p.points_along) + " points x 2 kinds x " +
                            std::to_string(p.rolls_deg.size()) + " roll(s)");
  grasps::useGraspSet(robot, pz, file);
  return robot;
}

void benchGrasps(const BenchGraspsOptions& o) {
  if (o.runs < 1) throw InputError("", "--runs", "must be at least 1");
  if (o.sizes.empty()) throw InputError("", "--sizes", "at least one size is needed");
  for (int t : o.threads)
    if (t < 1) throw InputError("", "--threads", "thread counts must be at least 1");
  if (o.zone_threads < 0) throw InputError("", "--zone-threads", "must be at least 1 (0: the first of --threads)");
  std::vector<int> ms;
  for (const auto& m : o.ms) ms.push_back(parseMOption(m));
  manipulation::SolveParams base;
  base.loop.time_budget_s = o.time_s;
  base.validate();
  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  for (const auto& name : o.problems) scene::validateProblem(pz, pz.problems.get(name));
  for (int n : o.sizes) (void)grasps::ringGraspsPerArm({}, n);  // bad sizes before any work

  // The roadmap every size uses: the one `regrip solve` uses, prepared once.
  const grasps::PuzzleRobot own = grasps::loadPuzzleRobot(pz);
  const std::filesystem::path base_file = solveStoreOrDefault("", pz, own, 1);
  const roadmap::Graph roadmap =
      roadmap::RoadmapStore::open(base_file, pz.scene.geometryHash(), false).loadGraph(Metric(pz.scene.metric_length));

  InterruptGuard guard;
  nlohmann::json sizes_json = nlohmann::json::array();
  if (!o.json)
    std::printf("roadmap %s (%d vertices, %d edges); %d run(s) a cell from zero learned costs, seeds 1..%d\n",
                base_file.c_str(), roadmap.vertexCount(), roadmap.edgeCount(), o.runs, o.runs);
  for (int per_arm : o.sizes) {
    std::filesystem::path set_file;
    const grasps::PuzzleRobot robot = robotWithRingSet(pz, per_arm, set_file);
    const std::filesystem::path file = manipulation::defaultStorePath(pz, robot);
    auto store = roadmap::RoadmapStore::open(file, pz.scene.geometryHash(), true);
    {
      const roadmap::Graph g = store.loadGraph(Metric(pz.scene.metric_length));
      if (g.vertexCount() == 0)
        store.saveGraph(roadmap, {{"scene_name", pz.scene.name}, {"growth_complete", "1"}, {"copied_from", base_file}});
      else if (g.vertexCount() != roadmap.vertexCount() || g.edgeCount() != roadmap.edgeCount())
        throw InputError(file.string(), "vertices",
                         "holds another roadmap than " + base_file.string() + ": remove it to let the bench remake it");
    }
    // Zones computed in the scene alone, as `zones build` does; the first thread
    // count's build is stored, the others are computed again and compared.
    const grasps::GraspChecker checker(robot.model, robot.X_WR, pz.scene.world(), robot.grasps);
    const std::string hash = grasps::zoneInputsHash(robot);
    nlohmann::json zones_json = nlohmann::json::array();
    const bool up_to_date = grasps::planZoneBuild(store, roadmap.vertexCount(), hash, false).reason ==
                            grasps::ZoneBuildPlan::Reason::kUpToDate;
    std::vector<roadmap::ZoneRecord> stored;
    for (std::size_t ti = 0; ti < o.threads.size(); ++ti) {
      grasps::ZoneParams zp;
      zp.threads = ti == 0 && o.zone_threads > 0 ? o.zone_threads : o.threads[ti];
      std::fprintf(stderr, "%d grasps per arm: zones on %d thread(s)...\n", per_arm, zp.threads);
      const auto t0 = Clock::now();
      if (ti == 0) {
        if (o.reuse_zones && up_to_date) {
          stored = sorted(store.loadZones());
          zones_json.push_back({{"threads", zp.threads}, {"seconds", nullptr}, {"reused", true}});
          continue;
        }
        const auto r = grasps::buildZones(store, checker, roadmap, hash, true, zp, {}, &InterruptGuard::flag());
        if (r.status == grasps::ZoneBuildResult::Status::kCancelled) std::exit(130);
        const double s = seconds(t0);
        stored = sorted(store.loadZones());
        zones_json.push_back({{"threads", zp.threads},
                              {"seconds", s},
                              {"records", r.records},
                              {"nonzero", r.nonzero},
                              {"identical", true}});
      } else {
        const auto r = grasps::computeZones(checker, roadmap, {}, zp, {}, &InterruptGuard::flag());
        if (r.cancelled) std::exit(130);
        const double s = seconds(t0);
        zones_json.push_back({{"threads", zp.threads},
                              {"seconds", s},
                              {"records", r.records.size()},
                              {"identical", sameBits(sorted(r.records), stored)}});
      }
    }
    const auto qs = manipulation::loadQueryStore(store, pz, robot);
    const roadmap::LearnedCosts fresh = roadmap::LearnedCosts::zeros(qs.graph);
    nlohmann::json cells = nlohmann::json::array();
    for (const auto& name : o.problems) {
      const scene::Problem& problem = pz.problems.get(name);
      const manipulation::SolveInputs in{pz, problem, robot, qs.graph, qs.zones};
      for (std::size_t mi = 0; mi < ms.size(); ++mi) {
        std::vector<std::vector<double>> selection(o.threads.size()), tested(o.threads.size()),
            switches(o.threads.size()), dead_ends(o.threads.size());
        std::vector<int> solved(o.threads.size(), 0), same(o.threads.size(), 0);
        for (int r = 1; r <= o.runs; ++r) {
          RunOutcome first;
          for (std::size_t ti = 0; ti < o.threads.size(); ++ti) {
            manipulation::SolveParams params = base;
            params.loop.search.m = ms[mi];
            params.loop.search.threads = o.threads[ti];
            params.model.seed = std::uint64_t(r);
            ompl_support::seedOmpl(std::uint32_t(r));
            roadmap::LearnedCosts costs = fresh;  // nothing kept between runs (paper Table I)
            const auto res = manipulation::solve(in, costs, params);
            RunOutcome out;
            out.solved = res.solved();
            for (const auto& h : res.outcome.holds) out.holds.emplace_back(h.arm, h.grasp, h.from, h.to);
            out.points = res.plan.points;
            if (ti == 0) first = out;
            same[ti] += out == first;
            std::fprintf(stderr, "  %d per arm, %s m=%s threads %d run %d/%d: %s, selection %.3f s, %d tested\n",
                         per_arm, name.c_str(), o.ms[mi].c_str(), o.threads[ti], r, o.runs,
                         manipulation::toString(res.outcome.status), res.grasp_selection_s, res.grasps_tested);
            if (!out.solved) continue;
            ++solved[ti];
            selection[ti].push_back(res.grasp_selection_s);
            tested[ti].push_back(res.grasps_tested);
            switches[ti].push_back(res.switches);
            dead_ends[ti].push_back(res.dead_ends);
          }
        }
        for (std::size_t ti = 0; ti < o.threads.size(); ++ti)
          cells.push_back({{"problem", name},
                           {"m", o.ms[mi]},
                           {"threads", o.threads[ti]},
                           {"runs", o.runs},
                           {"solved", solved[ti]},
                           {"grasp_selection_s", meanSd(selection[ti])},
                           {"grasps_tested", meanSd(tested[ti])},
                           {"grasp_switches", meanSd(switches[ti])},
                           {"dead_ends", meanSd(dead_ends[ti])},
                           {"same_as_first_threads", same[ti]}});
      }
    }
    sizes_json.push_back({{"per_arm", per_arm},
                          {"grasps_file", set_file.string()},
                          {"store", file.string()},
                          {"zones", zones_json},
                          {"cells", cells}});
    if (o.json) continue;
    std::printf("\n%d grasps per arm (%s; store %s)\n", per_arm, set_file.c_str(), file.c_str());
    for (const auto& z : zones_json) {
      if (z.value("reused", false))
        std::printf("  zones: reused (--reuse-zones), not timed\n");
      else
        std::printf("  zones on %d thread(s): %.1f s, %zu records%s\n", z["threads"].get<int>(),
                    z["seconds"].get<double>(), z["records"].get<std::size_t>(),
                    z["identical"].get<bool>() ? ", identical to the stored ones" : ", DIFFERENT from the stored ones");
    }
    std::printf("  %-8s %4s %7s %6s | %-17s %-13s %-9s %-5s %s\n", "problem", "m", "threads", "solved",
                "grasp select s", "tested", "switches", "dead", "same result as first thread count");
    for (const auto& c : cells)
      std::printf("  %-8s %4s %7d %3d/%-2d | %7.3f ± %-7.3f %5.0f ± %-5.0f %4.1f      %4.1f  %d/%d\n",
                  c["problem"].get<std::string>().c_str(), c["m"].get<std::string>().c_str(), c["threads"].get<int>(),
                  c["solved"].get<int>(), o.runs, c["grasp_selection_s"]["mean"].get<double>(),
                  c["grasp_selection_s"]["sd"].get<double>(), c["grasps_tested"]["mean"].get<double>(),
                  c["grasps_tested"]["sd"].get<double>(), c["grasp_switches"]["mean"].get<double>(),
                  c["dead_ends"]["mean"].get<double>(), c["same_as_first_threads"].get<int>(), o.runs);
    std::fflush(stdout);
  }

  // Scaling from the smallest to the largest size, on the first thread count
  // (issue 10: m = 8 at most 2x, m = all about linear in the grasp count).
  nlohmann::json scaling = nlohmann::json::array();
  const auto& lo = sizes_json.front();
  const auto& hi = sizes_json.back();
  const double size_ratio = double(hi["per_arm"].get<int>()) / lo["per_arm"].get<int>();
  for (std::size_t c = 0; c < lo["cells"].size(); ++c) {
    const auto &a = lo["cells"][c], &b = hi["cells"][c];
    if (a["threads"] != o.threads.front()) continue;
    const double ta = a["grasp_selection_s"]["mean"], tb = b["grasp_selection_s"]["mean"];
    const double ratio = ta > 0 ? tb / ta : 0;
    const bool eight = a["m"] == "8";
    nlohmann::json s{{"problem", a["problem"]}, {"m", a["m"]}, {"selection_ratio", ratio}, {"size_ratio", size_ratio}};
    if (eight) s["goal_at_most_2x"] = ratio <= 2.0;
    scaling.push_back(s);
  }
  if (o.json) {
    std::cout << nlohmann::json{{"sizes", sizes_json}, {"scaling", scaling}}.dump(2) << "\n";
    return;
  }
  if (sizes_json.size() < 2) return;
  std::printf("\ngrasp selection at %d / at %d grasps per arm (%.0fx the grasps), %d thread(s):\n",
              hi["per_arm"].get<int>(), lo["per_arm"].get<int>(), size_ratio, o.threads.front());
  for (const auto& s : scaling)
    std::printf("  %-8s m = %-3s %6.2fx%s\n", s["problem"].get<std::string>().c_str(),
                s["m"].get<std::string>().c_str(), s["selection_ratio"].get<double>(),
                s.contains("goal_at_most_2x")
                    ? (s["goal_at_most_2x"].get<bool>() ? "  (goal <= 2x: met)" : "  (goal <= 2x: NOT met)")
                    : "");
}

}  // namespace

void addGraspsBenchCommands(CLI::App& bench) {
  static BenchGraspsOptions o;
  auto* b = bench.add_subcommand(
      "grasps", "zones and grasp selection with generated ring grasp sets of several sizes, at 1 or more threads");
  addPuzzleOption(*b, o.puzzle);
  b->add_option("--sizes", o.sizes, "grasps per arm, e.g. 24,96,384 (grasps generate-ring --per-arm)")
      ->delimiter(',')
      ->capture_default_str();
  b->add_option("--threads", o.threads,
                "thread counts for the zone build and the candidates of a selection, e.g. 1,2; the first is "
                "the one compared across sizes")
      ->delimiter(',')
      ->capture_default_str();
  b->add_option("--zone-threads", o.zone_threads,
                "threads of the stored zone build when not the first of --threads (the 384-grasp build takes "
                "16x the 24-grasp one)");
  b->add_option("--problem", o.problems, "problem name(s); default: change flip dhook")->delimiter(',');
  b->add_option("--m", o.ms, "m value(s): numbers or 'all'; default: 8 all")->delimiter(',');
  b->add_option("--runs", o.runs, "runs per cell; run r uses seed r")->capture_default_str();
  b->add_option("--time", o.time_s, "time budget of each query [s]")->capture_default_str();
  b->add_flag("--reuse-zones", o.reuse_zones,
              "use zones a previous run left in a size's store instead of building (and timing) them again");
  b->add_flag("--json", o.json, "print every size's zones and cells, and the scaling ratios, as JSON");
  b->callback([] { benchGrasps(o); });
}

}  // namespace regrip::app
