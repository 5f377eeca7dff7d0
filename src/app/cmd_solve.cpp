// regrip solve: one manipulation query end to end (paper III-D; docs/architecture.md).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/bench_report.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "regrip/core/error.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/manipulation/solve.hpp"
#include "regrip/manipulation/store_setup.hpp"
#include "regrip/ompl_support/seed.hpp"
#include "regrip/plan/plan.hpp"
#include "regrip/roadmap/store.hpp"

namespace regrip::app {

namespace {

struct SolveOptions {
  std::string puzzle, robot, store, problem, m = "8", out, evaluation = "sequential", grasps;
  bool learn = false, json = false;
  std::uint64_t seed = 1;
  double time_s = 120;
  int threads = 1, max_paths = 8, parallel_paths = 1;
};

int solveCommand(const SolveOptions& o) {
  manipulation::SolveParams params;
  params.loop.search.m = parseMOption(o.m);
  params.loop.search.evaluation = parseEvaluationOption(o.evaluation);
  params.loop.search.threads = o.threads;
  params.loop.time_budget_s = o.time_s;
  params.loop.max_object_paths = o.max_paths;
  params.loop.parallel_paths = o.parallel_paths;
  params.model.seed = o.seed;
  params.validate();

  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  const scene::Problem& problem = pz.problems.get(o.problem);
  scene::validateProblem(pz, problem);
  const grasps::PuzzleRobot robot = loadRobotOption(pz, o.robot, o.grasps);
  const std::filesystem::path file = solveStoreOrDefault(o.store, pz, robot, o.seed);
  auto store = roadmap::RoadmapStore::open(file, pz.scene.geometryHash(), false);
  auto qs = manipulation::loadQueryStore(store, pz, robot);
  ompl_support::seedOmpl(std::uint32_t(o.seed));
  const manipulation::SolveInputs in{pz, problem, robot, qs.graph, qs.zones};
  const auto r = manipulation::solve(in, qs.costs, params);
  if (o.learn) store.saveCosts(qs.costs);  // dead-end bumps and success unbumps persist (paper III-D)
  // Only a plan the validator passed is written; a failed query leaves no plan file
  // behind (not even one of an earlier run under the same name).
  bool removed_stale = false;
  if (r.solved() && !o.out.empty()) {
    plan::writePlan(r.plan, o.out);
  } else if (!o.out.empty()) {
    std::error_code ec;
    removed_stale = std::filesystem::remove(o.out, ec);
  }

  if (o.json) {
    nlohmann::json j{{"status", manipulation::toString(r.outcome.status)},
                     {"problem", problem.name},
                     {"reason", r.outcome.reason},
                     {"store", file.string()},
                     {"m", o.m},
                     {"seed", o.seed},
                     {"puzzle_plan_s", r.puzzle_plan_s},
                     {"grasp_selection_s", r.grasp_selection_s},
                     {"plan_extraction_s", r.plan_extraction_s},
                     {"total_s", r.total_s},
                     {"grasp_switches", r.switches},
                     {"object_paths_tried", r.outcome.attempts.size()},
                     {"dead_ends", r.dead_ends},
                     {"grasps_tested", r.grasps_tested},
                     {"plans_refused_by_validation", r.validation_failures},
                     {"plan_points", r.plan.points.size()},
                     {"plan_duration_s", r.plan.points.empty() ? 0.0 : r.plan.points.back().time_from_start},
                     {"plan_file", r.solved() ? o.out : ""},
                     {"learned", o.learn},
                     {"attempts", attemptsJson(r.outcome.attempts)}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("problem %s (m = %s, seed %llu): %s\n", problem.name.c_str(), o.m.c_str(),
                static_cast<unsigned long long>(o.seed), manipulation::toString(r.outcome.status));
    std::printf("  stages [s]: puzzle plan %.3f | grasp selection %.3f | plan extraction %.3f   (total %.3f)\n",
                r.puzzle_plan_s, r.grasp_selection_s, r.plan_extraction_s, r.total_s);
    std::printf("  grasp switches %d, object paths tried %zu, dead ends %d, grasps tested %d\n", r.switches,
                r.outcome.attempts.size(), r.dead_ends, r.grasps_tested);
    if (r.solved())
      std::printf("  plan: %zu points, %.1f s of motion%s%s\n", r.plan.points.size(),
                  r.plan.points.back().time_from_start, o.out.empty() ? "" : ", written to ", o.out.c_str());
    else
      std::printf("  not solved: %s%s\n", r.outcome.reason.c_str(),
                  removed_stale ? (" (removed the stale " + o.out + ")").c_str() : "");
    if (r.validation_failures > 0)
      std::printf("  %d extracted plan%s refused by the validator and searched past\n", r.validation_failures,
                  r.validation_failures == 1 ? "" : "s");
    if (o.learn) std::printf("  learned costs saved in %s\n", file.c_str());
  }
  return r.solved() ? 0 : 1;
}

}  // namespace

manipulation::Evaluation parseEvaluationOption(const std::string& name) {
  if (name == "lockstep") return manipulation::Evaluation::kLockstep;
  if (name != "sequential")
    throw InputError("", "--evaluation", "must be 'sequential' or 'lockstep' (got '" + name + "')");
  return manipulation::Evaluation::kSequential;
}

std::filesystem::path solveStoreOrDefault(const std::string& store, const scene::Puzzle& puzzle,
                                          const grasps::PuzzleRobot& robot, std::uint64_t seed) {
  if (!store.empty()) return store;
  const std::filesystem::path file = manipulation::defaultStorePath(puzzle, robot);
  InterruptGuard guard;
  const auto st = manipulation::prepareStore(
      puzzle, robot, file, seed, [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); },
      &InterruptGuard::flag());
  if (st == manipulation::StoreSetupStatus::kCancelled) {
    std::fprintf(stderr, "interrupted: %s keeps what was built so far; run again to resume\n", file.c_str());
    std::exit(130);
  }
  return file;
}

int parseMOption(const std::string& m) {
  if (m == "all") return 0;
  try {
    std::size_t used = 0;
    const int v = std::stoi(m, &used);
    if (used == m.size() && v >= 1) return v;
  } catch (const std::exception&) {
  }
  throw InputError("", "--m", "must be a positive number of grasps or 'all' (got '" + m + "')");
}

void addSolveCommands(CLI::App& app) {
  static SolveOptions o;
  auto* s = app.add_subcommand("solve",
                               "plan the robot: object path, grasp sequence with hand-offs, arm motions (paper III-D)");
  addPuzzleOption(*s, o.puzzle);
  addRobotOption(*s, o.robot);
  addGraspsOption(*s, o.grasps);
  s->add_option("--problem", o.problem, "problem name")->required();
  s->add_option("--store", o.store,
                "roadmap store with zones (default: one for the puzzle and robot file in the user cache, built once)");
  s->add_option("--m", o.m, "grasps tested per selection before any other: a number, or 'all' (paper: 8)")
      ->capture_default_str();
  s->add_flag("--learn", o.learn,
              "keep the costs learned in this query (dead-end bumps, success unbumps) in the store");
  s->add_option("--seed", o.seed, "seed of every random choice (IK restarts, arm planning)")->capture_default_str();
  s->add_option("--time", o.time_s, "time budget of the query [s]")->capture_default_str();
  s->add_option("--max-paths", o.max_paths, "object paths tried before giving up")->capture_default_str();
  s->add_option("--parallel-paths", o.parallel_paths, "object paths searched at once (the planner's and alternatives)")
      ->capture_default_str();
  s->add_option("--threads", o.threads, "threads for the candidates of a selection (0: all cores)")
      ->capture_default_str();
  s->add_option("--evaluation", o.evaluation, "candidate evaluation: sequential or lockstep")->capture_default_str();
  s->add_flag("--json", o.json, "print one JSON object: status, stage times, counts, every object path tried");
  s->add_option("-o,--out", o.out, "write the plan (JSON, docs/formats.md) to this file");
  s->callback([] {
    const int rc = solveCommand(o);
    if (rc != 0) std::exit(rc);
  });
}

}  // namespace regrip::app
