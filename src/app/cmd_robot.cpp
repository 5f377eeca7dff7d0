// regrip grasps check | zones build | zones merge | zones info | bench ik (paper section III-B); the
// --grasps option shared by the commands that use the puzzle's robot.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "regrip/core/error.hpp"
#include "regrip/grasps/feasibility.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/grasps/zone_shards.hpp"
#include "regrip/grasps/zone_store.hpp"
#include "regrip/grasps/zones.hpp"
#include "regrip/roadmap/store.hpp"
#include "regrip/robot/ik.hpp"
#include "regrip/robot/mesh_collision.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app {

namespace {

using Clock = std::chrono::steady_clock;

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
  return v[i];
}

// ---- grasps check -------------------------------------------------------------------

struct GraspsCheckOptions {
  std::string puzzle, robot, grasps;
  bool json = false;
  std::uint64_t seed = 1;
};

int graspsCheck(const GraspsCheckOptions& o) {
  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  const grasps::PuzzleRobot pr = loadRobotOption(pz, o.robot, o.grasps);
  const auto& model = *pr.model;
  {
    // The robot at home must be clear of the scene, or nothing else means anything.
    const grasps::GraspChecker checker(pr.model, pr.X_WR, pz.scene.world(), pr.grasps);
    grasps::GraspWorkspace ws(checker);
    robot::updateKinematics(model, pr.X_WR, ws.robot);
    const auto c = checker.collision().check(ws.robot);
    if (!c.free) throw InputError(pr.file.string(), "base_pose", "the robot at home collides: " + c.str());
  }
  nlohmann::json report = nlohmann::json::array();
  if (!o.json)
    std::printf("puzzle %s: robot '%s' (%zu links, %d joints, %zu arms), %zu grasps in %s\n", pz.dir.string().c_str(),
                model.name().c_str(), model.links().size(), model.variableCount(), model.arms().size(),
                pr.grasps.grasps.size(), pr.grasps.file.string().c_str());
  if (const std::string m = robot::summarizeMeshCollision(model).str(); !m.empty() && !o.json)
    std::printf("%s\n", m.c_str());  // docs/robot.md, "Mesh collision"
  if (!o.json)                       // it passed, or the set would not have loaded
    std::printf(
        "touch check: %zu grasp-arm pairs touching the %s, largest fingertip gap %.2f mm (at most %.2f), "
        "deepest %.2f mm (at most %.2f)\n",
        pr.touch.checks.size(), pz.scene.movable.name.c_str(), pr.touch.maxGap() * 1e3,
        pr.touch.tolerance.max_gap * 1e3, pr.touch.maxDepth() * 1e3, pr.touch.tolerance.max_depth * 1e3);
  int ungraspable = 0;
  for (const auto& problem : pz.problems.problems) {
    const grasps::GraspChecker checker(pr.model, pr.X_WR, pz.worldFor(problem), pr.grasps);
    grasps::GraspWorkspace ws(checker);
    if (!o.json) std::printf("problem %s\n", problem.name.c_str());
    nlohmann::json jp{{"problem", problem.name}};
    for (const char* which : {"start", "goal"}) {
      const Configuration& X = std::string(which) == "start" ? problem.start : problem.goal;
      int any = 0;
      nlohmann::json jw = nlohmann::json::object();
      for (int a = 0; a < int(model.arms().size()); ++a) {
        std::vector<std::string> ok;
        std::map<std::string, int> why;
        const auto list = pr.grasps.forArm(model.arm(a).name);
        for (int g : list) {
          Rng rng(grasps::zoneSeed(o.seed, 0, a, g));
          const auto f = grasps::checkAtPose(checker, ws, a, g, X, rng);
          if (f.feasible)
            ok.push_back(pr.grasps.grasps[g].id);
          else
            ++why[f.reason == grasps::Stop::kCollision ? "collision " + f.hit.str() : grasps::toString(f.reason)];
        }
        any += int(ok.size());
        jw[model.arm(a).name] = {{"feasible", ok}, {"infeasible", why}};
        if (!o.json) {
          std::printf("  %-5s %-6s %2zu/%zu feasible:", which, model.arm(a).name.c_str(), ok.size(), list.size());
          for (const auto& id : ok) std::printf(" %s", id.c_str());
          std::printf("\n");
          for (const auto& [reason, n] : why) std::printf("               %2d infeasible: %s\n", n, reason.c_str());
        }
      }
      if (any == 0) {
        ++ungraspable;
        if (!o.json) std::printf("  %-5s NO ARM CAN GRASP THE OBJECT HERE\n", which);
      }
      jp[which] = jw;
    }
    report.push_back(jp);
  }
  if (o.json) std::cout << report.dump(2) << "\n";
  if (ungraspable) {
    std::fprintf(stderr, "regrip: %d problem start/goal configurations cannot be grasped by any arm\n", ungraspable);
    return 1;
  }
  return 0;
}

// ---- zones build | merge | info -------------------------------------------------------

struct ZonesBuildOptions {
  std::string puzzle, robot, store, grasps;
  int threads = 0;
  bool all = false;
  std::uint64_t seed = 1;
  std::string shard, out;  ///< --shard I/N --out FILE: one slice into a shard file (docs/robot.md)
};

void progressBar(std::size_t done, std::size_t total, double seconds) {
  const int width = 30;
  const int filled = total ? int(width * done / total) : width;
  std::fprintf(stderr, "\rzones [%s%s] %zu/%zu vertices, %.0f s", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done, total, seconds);
  std::fflush(stderr);
}

/// `zones build --shard I/N --out FILE`: the slice into a shard file; the store is only read.
int zonesBuildShard(const ZonesBuildOptions& o, const grasps::PuzzleRobot& pr, const roadmap::RoadmapStore& store,
                    const roadmap::Graph& graph, const grasps::GraspChecker& checker,
                    const grasps::ZoneParams& params) {
  const grasps::ZoneShard& shard = params.shard;
  const grasps::ZoneInputs inputs = grasps::zoneInputs(pr, checker.params(), params);
  const grasps::ZoneBuildPlan plan = grasps::planZoneBuild(store, graph.vertexCount(), inputs.hash, o.all);
  if (plan.reason == grasps::ZoneBuildPlan::Reason::kUpToDate)
    std::fprintf(stderr, "zones of %s are up to date: shard %s holds nothing to merge\n", o.store.c_str(),
                 shard.str().c_str());
  else
    std::fprintf(stderr, "computing shard %s of the zones for %zu of %d vertices, %zu arms, %zu grasps (%s)\n",
                 shard.str().c_str(), plan.vertices.size(), graph.vertexCount(), pr.model->arms().size(),
                 pr.grasps.grasps.size(), grasps::toString(plan.reason));
  InterruptGuard guard;
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const grasps::ZoneShardResult r = grasps::buildZoneShard(
      store, checker, graph, inputs, o.all, params, o.out,
      [&](std::size_t d, std::size_t t) { progressBar(d, t, elapsed()); }, &InterruptGuard::flag());
  if (!plan.vertices.empty()) std::fprintf(stderr, "\n");
  if (r.status == grasps::ZoneShardResult::Status::kCancelled) {
    std::fprintf(stderr, "interrupted after %zu of %zu vertices: no shard written to %s\n", r.vertices_done,
                 plan.vertices.size(), o.out.c_str());
    return 130;
  }
  std::printf(
      "zones shard %s -> %s: %zu of the %zu (vertex, arm, grasp) records of %zu vertices, %zu with a "
      "non-zero zone, %.1f s on %d threads\n",
      shard.str().c_str(), o.out.c_str(), r.records, r.tasks, plan.vertices.size(), r.nonzero, elapsed(),
      o.threads > 0 ? o.threads : int(std::thread::hardware_concurrency()));
  return 0;
}

int zonesBuild(const ZonesBuildOptions& o) {
  if (o.threads < 0) throw InputError("", "--threads", "must be >= 0");
  grasps::ZoneParams params;
  params.threads = o.threads;
  params.seed = o.seed;
  if (!o.shard.empty() || !o.out.empty()) {
    if (o.shard.empty()) throw InputError("", "--shard", "--out FILE writes a shard: give --shard I/N with it");
    params.shard = grasps::ZoneShard::parse(o.shard, "--shard");
    if (o.out.empty()) throw InputError("", "--out", "--shard I/N writes its slice to a file: give --out FILE");
  }
  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  const grasps::PuzzleRobot pr = loadRobotOption(pz, o.robot, o.grasps);
  auto store = roadmap::RoadmapStore::open(o.store, pz.scene.geometryHash(), false);
  const roadmap::Graph graph = store.loadGraph(Metric(pz.scene.metric_length));
  // Zones are computed in the scene alone (paper III-B: offline, after roadmap
  // construction); problem obstacles are the online planner's business.
  const grasps::GraspChecker checker(pr.model, pr.X_WR, pz.scene.world(), pr.grasps);
  if (!o.out.empty()) return zonesBuildShard(o, pr, store, graph, checker, params);
  const std::string hash = grasps::zoneInputsHash(pr, checker.params(), params);
  const grasps::ZoneBuildPlan plan = grasps::planZoneBuild(store, graph.vertexCount(), hash, o.all);
  if (plan.reason == grasps::ZoneBuildPlan::Reason::kUpToDate) {
    std::printf("zones of %s are up to date (%d vertices)\n", o.store.c_str(), graph.vertexCount());
    return 0;
  }
  const std::size_t n = plan.vertices.size();
  std::fprintf(stderr, "computing zones for %zu of %d vertices, %zu arms, %zu grasps (%s)\n", n, graph.vertexCount(),
               pr.model->arms().size(), pr.grasps.grasps.size(), grasps::toString(plan.reason));
  if (const std::string m = robot::summarizeMeshCollision(*pr.model).str(); !m.empty())
    std::fprintf(stderr, "%s\n", m.c_str());  // docs/robot.md, "Mesh collision"
  InterruptGuard guard;
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const grasps::ZoneBuildResult r = grasps::buildZones(
      store, checker, graph, hash, o.all, params, [&](std::size_t d, std::size_t t) { progressBar(d, t, elapsed()); },
      &InterruptGuard::flag());
  if (n == 0) return 0;
  std::fprintf(stderr, "\n");
  if (r.status == grasps::ZoneBuildResult::Status::kCancelled) {
    std::fprintf(stderr, "interrupted after %zu of %zu vertices: nothing stored, %s keeps its previous zones\n",
                 r.vertices_done, n, o.store.c_str());
    return 130;
  }
  std::printf(
      "zones %s: %zu vertices, %zu (vertex, arm, grasp) records, %zu with a non-zero zone, %.1f s on %d threads\n",
      o.store.c_str(), n, r.records, r.nonzero, elapsed(),
      o.threads > 0 ? o.threads : int(std::thread::hardware_concurrency()));
  return 0;
}

int zonesMerge(const std::string& file, const std::vector<std::string>& shard_files) {
  // The store must exist and be a store; the shards say which scene and roadmap they are of.
  auto store = roadmap::RoadmapStore::openForReading(file);
  const std::vector<std::filesystem::path> shards(shard_files.begin(), shard_files.end());
  const grasps::ZoneMergeResult r = grasps::mergeZoneShards(store, shards);
  if (r.status == grasps::ZoneMergeResult::Status::kNothingToMerge) {
    std::printf("zones of %s were up to date when the %d shards were built: nothing merged\n", file.c_str(), r.shards);
    return 0;
  }
  std::printf(
      "merged %d shards into %s: %zu vertices (%s), %zu (vertex, arm, grasp) records, %zu with a non-zero "
      "zone, inputs hash %s\n",
      r.shards, file.c_str(), r.vertices, grasps::toString(r.reason), r.records, r.nonzero, r.inputs_hash.c_str());
  return 0;
}

void zonesInfo(const std::string& file, const std::string& puzzle, const std::string& robot, const std::string& grasps,
               bool json) {
  auto store = roadmap::RoadmapStore::openForReading(file);
  const auto zones = store.loadZones();
  // Arm and grasp names from the puzzle's robot, when it loads; a --robot file
  // that does not load is an error.
  std::vector<std::string> arm_names;
  try {
    const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(puzzle));
    const grasps::PuzzleRobot pr = loadRobotOption(pz, robot, grasps);
    for (const auto& a : pr.model->arms()) arm_names.push_back(a.name);
  } catch (const InputError&) {
    if (!robot.empty() || !grasps.empty()) throw;
  }
  const std::vector<double> edges{0.0, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1};
  std::map<int, std::vector<double>> by_arm;
  std::set<int> vertices;
  for (const auto& z : zones) {
    by_arm[z.arm].push_back(z.length);
    vertices.insert(z.vertex);
  }
  nlohmann::json out{{"store", file},
                     {"records", zones.size()},
                     {"vertices", vertices.size()},
                     {"grasp_set_hash", store.metadata("grasp_set_hash")},
                     {"arms", nlohmann::json::array()}};
  if (!json)
    std::printf("zones in %s: %zu records over %zu vertices (inputs hash %s)\n", file.c_str(), zones.size(),
                vertices.size(), store.metadata("grasp_set_hash", "none").c_str());
  for (const auto& [arm, lengths] : by_arm) {
    const std::string name = arm < int(arm_names.size()) ? arm_names[arm] : "arm " + std::to_string(arm);
    std::vector<int> hist(edges.size() + 1, 0);
    std::vector<double> nonzero;
    for (double l : lengths) {
      if (l <= 0) {
        ++hist[0];
        continue;
      }
      nonzero.push_back(l);
      std::size_t b = 1;
      while (b < edges.size() && l > edges[b]) ++b;
      ++hist[b];
    }
    nlohmann::json h = nlohmann::json::array();
    for (std::size_t b = 0; b < hist.size(); ++b) {
      const std::string label = b == 0 ? "0"
                                : b == edges.size()
                                    ? "> " + std::to_string(edges.back())
                                    : "(" + std::to_string(edges[b - 1]) + ", " + std::to_string(edges[b]) + "]";
      h.push_back({{"range", label}, {"count", hist[b]}});
    }
    out["arms"].push_back({{"arm", name},
                           {"pairs", lengths.size()},
                           {"feasible", nonzero.size()},
                           {"median_nonzero", quantile(nonzero, 0.5)},
                           {"max", nonzero.empty() ? 0.0 : *std::max_element(nonzero.begin(), nonzero.end())},
                           {"histogram", h}});
    if (!json) {
      std::printf("arm %s: %zu (vertex, grasp) pairs, %zu with a non-zero zone (median %.4f, max %.4f)\n", name.c_str(),
                  lengths.size(), nonzero.size(), quantile(nonzero, 0.5),
                  nonzero.empty() ? 0.0 : *std::max_element(nonzero.begin(), nonzero.end()));
      for (std::size_t b = 0; b < hist.size(); ++b) {
        const std::string label = b == 0 ? "           0" : b == edges.size() ? "      > 0.1" : "";
        if (b == 0 || b == edges.size())
          std::printf("  %-18s %6d\n", label.c_str(), hist[b]);
        else
          std::printf("  (%.3f, %.3f]     %6d\n", edges[b - 1], edges[b], hist[b]);
      }
    }
  }
  if (json) std::cout << out.dump(2) << "\n";
}

// ---- bench ik ---------------------------------------------------------------------------

struct BenchIkOptions {
  std::string puzzle, robot, arm = "left";
  int poses = 10000;
  std::uint64_t seed = 1;
  bool json = false;
};

nlohmann::json summary(const std::vector<double>& us, int ok, long iterations) {
  const double n = double(us.size());
  return {{"success_rate", n > 0 ? ok / n : 0.0},
          {"median_us", quantile(us, 0.5)},
          {"p95_us", quantile(us, 0.95)},
          {"mean_iterations", n > 0 ? double(iterations) / n : 0.0}};
}

void benchIk(const BenchIkOptions& o) {
  if (o.poses < 1) throw InputError("", "--poses", "must be at least 1");
  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  const grasps::PuzzleRobot pr = loadRobotOption(pz, o.robot);
  const int a = pr.model->armIndex(o.arm);
  if (a < 0) throw InputError("", "--arm", "robot '" + pr.model->name() + "' has no arm '" + o.arm + "'");
  const auto& chain = pr.model->arm(a).chain;
  const robot::IkParams P;
  Rng rng(o.seed);
  // Cold: targets are FK of uniform random joint vectors within the limits (so every
  // target is reachable); every solve starts from the middle of the joint ranges.
  std::vector<double> cold_us;
  int cold_ok = 0;
  long cold_it = 0;
  for (int i = 0; i < o.poses; ++i) {
    const robot::ArmVector q = chain.random(rng);
    const Configuration X = chain.pose(q);
    const auto t0 = Clock::now();
    const auto r = robot::solveIk(chain, X, chain.middle(), rng, P);
    cold_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    cold_ok += r.solved();
    cold_it += r.iterations;
  }
  // Tracking: random walks in joint space (steps of up to 0.02 rad a joint, about
  // 1 cm at the tool; a new walk every 100 steps); each target is FK of the next
  // state, each solve seeded by the previous solution. Success: solved without a jump.
  std::vector<double> track_us;
  int track_ok = 0;
  long track_it = 0;
  robot::ArmVector q = chain.random(rng), prev = q;
  for (int i = 0; i < o.poses; ++i) {
    if (i % 100 == 0) prev = q = chain.random(rng);
    robot::ArmVector dq;
    for (int k = 0; k < robot::kMaxArmDof; ++k) dq[k] = rng.uniform(-0.02, 0.02);
    q = chain.clamp(q + dq);
    const Configuration X = chain.pose(q);
    const auto t0 = Clock::now();
    const auto r = robot::trackIk(chain, X, prev, P);
    track_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    track_ok += r.solved();
    track_it += r.iterations;
    prev = r.solved() ? r.q : q;
  }
  const nlohmann::json out{{"robot", pr.model->name()},
                           {"arm", o.arm},
                           {"poses", o.poses},
                           {"seed", o.seed},
                           {"cold", summary(cold_us, cold_ok, cold_it)},
                           {"tracking", summary(track_us, track_ok, track_it)}};
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("IK on %s arm '%s', %d random reachable poses (seed %llu), tolerances %g m / %g rad\n",
              pr.model->name().c_str(), o.arm.c_str(), o.poses, static_cast<unsigned long long>(o.seed),
              P.position_tolerance, P.orientation_tolerance);
  std::printf("%-9s %12s %11s %9s %16s\n", "mode", "success [%]", "median [us]", "p95 [us]", "iterations/solve");
  for (const char* m : {"cold", "tracking"})
    std::printf("%-9s %12.3f %11.2f %9.2f %16.1f\n", m, 100 * out[m]["success_rate"].get<double>(),
                out[m]["median_us"].get<double>(), out[m]["p95_us"].get<double>(),
                out[m]["mean_iterations"].get<double>());
}

}  // namespace

namespace {
// --package-path of whichever command runs (one per process): every command that
// loads the robot takes it beside --robot, and loadRobotOption reads it.
std::vector<std::string> g_package_path;
}  // namespace

void addPackagePathOption(CLI::App& cmd) {
  cmd.add_option("--package-path", g_package_path,
                 "directory holding ROS packages for package:// URIs, searched before the robot file's package_path, "
                 "ROS_PACKAGE_PATH and AMENT_PREFIX_PATH (repeatable; docs/robot.md)")
      ->check(CLI::ExistingDirectory);
}

std::vector<std::filesystem::path> packagePathOption() { return {g_package_path.begin(), g_package_path.end()}; }

CLI::Option* addRobotOption(CLI::App& cmd, std::string& file) {
  addPackagePathOption(cmd);
  return cmd.add_option("--robot", file,
                        "robot file (docs/robot.md): which robot and where it stands; default: the puzzle's robot.yaml "
                        "(the bundled puzzle also has robot_far.yaml, docs/solve.md)");
}

void addGraspsOption(CLI::App& cmd, std::string& file) {
  cmd.add_option("--grasps", file, "grasp set (regrip-grasps/1) instead of the puzzle's grasps.yaml")
      ->check(CLI::ExistingFile);
}

grasps::PuzzleRobot loadRobotOption(const scene::Puzzle& puzzle, const std::string& robot_file,
                                    const std::string& grasps_file) {
  // With --grasps the puzzle's own set is not read (it may not fit the object).
  grasps::PuzzleRobot pr =
      grasps::loadPuzzleRobot(puzzle, robot_file, packagePathOption(),
                              grasps_file.empty() ? grasps::PuzzleGrasps::kLoad : grasps::PuzzleGrasps::kSkip);
  if (!grasps_file.empty()) grasps::useGraspSet(pr, puzzle, grasps_file);
  // The limits no file states are said once (docs/robot.md, "Joint limits"): plans
  // are timed with them.
  const auto& d = pr.model->defaultedLimits();
  auto list = [](const std::vector<std::string>& names) {
    std::string s;
    for (std::size_t k = 0; k < names.size() && k < 4; ++k) s += (k ? ", " : "") + names[k];
    return names.size() > 4 ? s + ", ... (" + std::to_string(names.size()) + " joints)" : s;
  };
  if (!d.velocity.empty())
    std::fprintf(stderr, "note: no velocity limit for %s: %g rad/s (m/s) assumed\n", list(d.velocity).c_str(),
                 d.default_velocity);
  if (!d.acceleration.empty())
    std::fprintf(stderr,
                 "note: no acceleration limit for %s: %g rad/s^2 (m/s^2) assumed; give them in a joint_limits.yaml "
                 "(docs/robot.md, \"Joint limits\")\n",
                 list(d.acceleration).c_str(), d.default_acceleration);
  return pr;
}

void addRobotCommands(CLI::App& app) {
  auto* gr = app.add_subcommand("grasps", "grasp sets (paper section III-B)");
  gr->require_subcommand(1);
  static GraspsCheckOptions gc;
  auto* check =
      gr->add_subcommand("check", "per problem: which grasps are feasible for which arm at the start and at the goal");
  addPuzzleOption(*check, gc.puzzle);
  addRobotOption(*check, gc.robot);
  addGraspsOption(*check, gc.grasps);
  check->add_flag("--json", gc.json, "print the report as JSON");
  check->add_option("--seed", gc.seed, "seed of the IK restarts")->capture_default_str();
  check->callback([] {
    const int rc = graspsCheck(gc);
    if (rc != 0) std::exit(rc);
  });
  addGraspsGenerateCommand(*gr);

  auto* zn = app.add_subcommand("zones", "grasp zones z(x, g) on the roadmap (paper section III-B)");
  zn->require_subcommand(1);
  static ZonesBuildOptions zb;
  auto* build = zn->add_subcommand(
      "build",
      "compute the zones of every roadmap vertex whose edges changed (all of them for a new grasp set or robot)");
  addPuzzleOption(*build, zb.puzzle);
  addRobotOption(*build, zb.robot);
  addGraspsOption(*build, zb.grasps);
  build->add_option("--store", zb.store, "roadmap store (SQLite file, from `regrip roadmap build`)")->required();
  build->add_option("--threads", zb.threads, "worker threads (0: all cores)")->capture_default_str();
  build->add_flag("--all", zb.all, "recompute every vertex");
  build->add_option("--seed", zb.seed, "base seed of the per-(vertex, arm, grasp) IK restarts")->capture_default_str();
  build->add_option("--shard", zb.shard,
                    "compute only slice I of N (1 <= I <= N) of the (vertex, arm, grasp) work, into --out; the "
                    "store is only read (`zones merge` puts the N shards in; docs/robot.md)");
  build->add_option("--out", zb.out, "with --shard: the shard file to write (replaced when it exists)");
  build->callback([] {
    const int rc = zonesBuild(zb);
    if (rc != 0) std::exit(rc);
  });
  static std::string merge_store;
  static std::vector<std::string> merge_shards;
  auto* merge = zn->add_subcommand(
      "merge", "put the N shards of one `zones build --shard I/N` into the store, in one transaction (all N needed)");
  merge->add_option("--store", merge_store, "roadmap store the shards were built from")->required();
  merge->add_option("shards", merge_shards, "shard files (all N of one build, in any order)")->required();
  merge->callback([] {
    const int rc = zonesMerge(merge_store, merge_shards);
    if (rc != 0) std::exit(rc);
  });
  static std::string info_store, info_puzzle, info_robot, info_grasps;
  static bool info_json = false;
  auto* info = zn->add_subcommand("info", "per arm: feasible (vertex, grasp) pairs and a histogram of zone lengths");
  info->add_option("--store", info_store, "roadmap store")->required();
  addPuzzleOption(*info, info_puzzle);
  addRobotOption(*info, info_robot);
  addGraspsOption(*info, info_grasps);
  info->add_flag("--json", info_json, "print as JSON");
  info->callback([] { zonesInfo(info_store, info_puzzle, info_robot, info_grasps, info_json); });
}

void addRobotBenchCommands(CLI::App& bench) {
  addGraspsBenchCommands(bench);
  static BenchIkOptions o;
  auto* ik =
      bench.add_subcommand("ik", "IK success rate and time per solve, cold and tracking, on random reachable poses");
  addPuzzleOption(*ik, o.puzzle);
  addRobotOption(*ik, o.robot);
  ik->add_option("--poses", o.poses, "number of poses (each mode)")->capture_default_str();
  ik->add_option("--arm", o.arm, "arm name")->capture_default_str();
  ik->add_option("--seed", o.seed, "seed of the pose generator and the restarts")->capture_default_str();
  ik->add_flag("--json", o.json, "print one JSON object: success_rate, median_us, p95_us for cold and tracking");
  ik->callback([] { benchIk(o); });
}

}  // namespace regrip::app
