// regrip bench solve: the manipulation level measured as in paper Table I
// (docs/benchmarks.md, "Manipulation level"): per problem and m, runs from zero
// learned costs, the three stage times, the search's counts, and the search's
// overhead against just verifying the sequence it found. The runs are
// manipulation::runSolveBench's; this file parses, prints and writes records.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/bench_report.hpp"
#include "app/commands.hpp"
#include "regrip/core/error.hpp"
#include "regrip/manipulation/bench.hpp"

namespace regrip::app {

namespace {

struct BenchSolveOptions {
  std::string puzzle, robot, grasps, store, records, evaluation = "sequential";
  std::vector<std::string> problems;  ///< empty: every problem of the puzzle's problems.yaml
  std::vector<std::string> ms{"8", "all"};
  int runs = 5, threads = 1, max_paths = 8;
  double time_s = 120;
  bool json = false;
};

void benchSolve(const BenchSolveOptions& o) {
  manipulation::SolveBenchParams params;
  params.base.loop.search.evaluation = parseEvaluationOption(o.evaluation);
  params.base.loop.search.threads = o.threads;
  params.base.loop.time_budget_s = o.time_s;
  params.base.loop.max_object_paths = o.max_paths;
  params.ms.clear();
  for (const auto& m : o.ms) params.ms.push_back(parseMOption(m));
  params.runs = o.runs;

  const BenchStore bs = openBenchStore(o.puzzle, o.robot, o.grasps, o.store, o.problems);
  params.problems = o.problems.empty() ? bs.puzzle.problems.names() : o.problems;
  params.validate();
  std::ofstream rec;
  if (!o.records.empty()) {
    rec.open(o.records, std::ios::app);
    if (!rec) throw InputError(o.records, "", "cannot open the records file for writing");
  }
  if (!o.json)
    std::printf(
        "store %s; %d run(s) a cell from zero learned costs; evaluation %s, threads %d\n"
        "%-16s %4s %6s | %-15s %-15s %-15s | %-9s %7s %5s %5s | %9s %8s\n",
        bs.file.c_str(), o.runs, o.evaluation.c_str(), o.threads, "problem", "m", "solved", "puzzle plan s",
        "grasp select s", "extraction s", "switches", "tested", "dead", "paths", "verify s", "overhead");
  manipulation::SolveBenchReport report;
  report.run = [&](const manipulation::BenchRun& r) {
    if (rec) {
      nlohmann::json j = runJson(r);
      j["bench"] = "solve";
      j["evaluation"] = o.evaluation;
      j["threads"] = o.threads;
      rec << j.dump() << "\n";
      rec.flush();
    }
    std::fprintf(stderr, "  %s m=%s run %d/%d: %s, selection %.3f s, extraction %.3f s, %d switch(es)%s%s\n",
                 r.problem.c_str(), mLabel(r.m).c_str(), r.run, o.runs, manipulation::toString(r.status),
                 r.grasp_selection_s, r.plan_extraction_s, r.switches, r.verification ? ", verification " : "",
                 r.verification ? manipulation::toString(*r.verification) : "");
  };
  report.cell = [&](const manipulation::BenchCell& c) {
    if (o.json) return;
    const auto& s = c.summary;
    std::printf("%-16s %4s %3d/%-2d | %-15s %-15s %-15s | %4.1f±%-4.1f %7.0f %5.1f %5.1f | %9.4f %7.1fx\n",
                c.problem.c_str(), mLabel(c.m).c_str(), s.solved, s.runs, meanSdText(s.puzzle_plan_s).c_str(),
                meanSdText(s.grasp_selection_s).c_str(), meanSdText(s.plan_extraction_s).c_str(), s.switches.mean,
                s.switches.sd, s.grasps_tested.mean, s.dead_ends.mean, s.object_paths.mean, s.verify_s.mean,
                s.overhead);
    std::fflush(stdout);
  };
  const auto cells = manipulation::runSolveBench(bs.setup(), params, report);
  // The paper's ratio m = infinity / m = 8 (Table I), from the same process.
  const auto ratios = manipulation::selectionRatios(cells, 8);
  if (o.json) {
    nlohmann::json jc = nlohmann::json::array();
    for (const auto& c : cells) {
      nlohmann::json j = cellJson(c);
      j["evaluation"] = o.evaluation;
      j["threads"] = o.threads;
      jc.push_back(j);
    }
    std::cout << nlohmann::json{{"store", bs.file.string()}, {"cells", jc}, {"ratio_all_over_8", ratios}}.dump(2)
              << "\n";
  } else {
    for (const auto& [name, r] : ratios) std::printf("grasp selection m = all / m = 8: %-16s %.2fx\n", name.c_str(), r);
  }
}

}  // namespace

void addSolveBenchCommands(CLI::App& bench) {
  static BenchSolveOptions o;
  auto* s = bench.add_subcommand(
      "solve", "the manipulation level as in paper Table I: runs per problem and m from zero learned costs");
  addPuzzleOption(*s, o.puzzle);
  addRobotOption(*s, o.robot);
  addGraspsOption(*s, o.grasps);
  s->add_option("--store", o.store, "roadmap store with zones (default: the one `regrip solve` uses, built once)");
  s->add_option("--problem", o.problems, "problem name(s); default: every problem of the puzzle");
  s->add_option("--runs", o.runs, "runs per problem and m; run r uses seed r")->capture_default_str();
  s->add_option("--m", o.ms, "m value(s): numbers or 'all'; default: 8 all");
  s->add_option("--threads", o.threads, "threads for the candidates of a selection (0: all cores)")
      ->capture_default_str();
  s->add_option("--evaluation", o.evaluation, "candidate evaluation: sequential or lockstep")->capture_default_str();
  s->add_option("--time", o.time_s, "time budget of each query [s]")->capture_default_str();
  s->add_option("--max-paths", o.max_paths, "object paths tried before a query gives up")->capture_default_str();
  s->add_flag("--json", o.json, "print the summary as JSON: one object per problem and m, and the ratios");
  s->add_option("--records", o.records, "append one JSON line per run to this file");
  s->callback([] { benchSolve(o); });
  addTableBenchCommands(bench);  // bench table1 | table2 (cmd_bench_tables.cpp)
}

}  // namespace regrip::app
