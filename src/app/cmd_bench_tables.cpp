// regrip bench table1 | table2: the paper's Tables I and II re-made, the paper's
// numbers beside ours and its claims checked (docs/benchmarks.md, "Paper Table I",
// "Paper Table II"). The runs and the claims are manipulation::runTable1 /
// runTable2's; this file parses, prints, and with --out writes the JSON, the
// markdown tables and the plots.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/bench_report.hpp"
#include "app/commands.hpp"
#include "regrip/core/error.hpp"
#include "regrip/manipulation/paper_tables.hpp"

namespace regrip::app {

namespace {

namespace mp = manipulation;

struct TableOptions {
  std::string puzzle, robot, grasps, store, out;
  int runs = 5;
  std::uint64_t seed = 1;
  bool json = false;
};

std::string fixed(double v, int digits) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

nlohmann::json claimsJson(const std::vector<mp::Claim>& claims) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& c : claims)
    a.push_back({{"id", c.id}, {"statement", c.statement}, {"status", mp::toString(c.status)}, {"detail", c.detail}});
  return a;
}

void printClaims(std::ostream& os, const std::vector<mp::Claim>& claims, bool markdown) {
  for (const auto& c : claims) {
    if (markdown)
      os << "- **" << mp::toString(c.status) << "**: " << c.statement << ". Measured: " << c.detail << ".\n";
    else
      os << "  " << mp::toString(c.status) << "  " << c.id << ": " << c.statement << "\n      " << c.detail << "\n";
  }
}

void writeOut(const std::string& dir, const std::string& name, const nlohmann::json& j, const std::string& md) {
  writeTextFile(dir, name + ".json", j.dump(2) + "\n");
  writeTextFile(dir, name + ".md", md);
  std::fprintf(stderr, "wrote %s/%s.json and %s.md\n", dir.c_str(), name.c_str(), name.c_str());
  runPlotScript(dir, name + ".json");
}

// ---------------------------------------------------------------- Table I

nlohmann::json paperRowJson(const mp::PaperTable1Row* p) {
  if (!p) return nullptr;
  return {{"puzzle_plan_s", meanSdJson(p->puzzle_plan_s)},
          {"grasp_selection_s", meanSdJson(p->grasp_selection_s)},
          {"plan_extraction_s", meanSdJson(p->plan_extraction_s)},
          {"grasp_switches", p->switches}};
}

double paperRatio(const std::string& problem) {
  const auto* all = mp::paperTable1Row(problem, 0);
  const auto* m8 = mp::paperTable1Row(problem, 8);
  return all && m8 ? all->grasp_selection_s.mean / m8->grasp_selection_s.mean : 0;
}

std::string table1Markdown(const mp::Table1& t, const std::vector<std::string>& problems, const nlohmann::json& prov,
                           int runs) {
  std::ostringstream s;
  s << "Paper Table I re-made (`regrip bench table1`): " << runs
    << " runs per problem and mode, each from zero learned costs, run r with seed r. Made " << provenanceLine(prov)
    << ". Paper: a 2012 laptop (Intel i5-3210M, 2.5 GHz), 5 runs.\n\n"
    << "| problem | m | solved | puzzle plan [s] | paper | grasp selection [s] | paper | plan extraction [s] | paper "
       "| switches (range) | paper | grasps tested |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : t.cells) {
    const auto& m = c.summary;
    const auto* p = mp::paperTable1Row(c.problem, c.m);
    auto paper = [&](const mp::MeanSd mp::PaperTable1Row::*f) { return p ? meanSdText(p->*f, 2) : "—"; };
    s << "| " << c.problem << " | " << (c.m == 0 ? "∞" : mLabel(c.m)) << " | " << m.solved << "/" << m.runs << " | "
      << meanSdText(m.puzzle_plan_s, 4) << " | " << paper(&mp::PaperTable1Row::puzzle_plan_s) << " | "
      << meanSdText(m.grasp_selection_s) << " | " << paper(&mp::PaperTable1Row::grasp_selection_s) << " | "
      << meanSdText(m.plan_extraction_s) << " | " << paper(&mp::PaperTable1Row::plan_extraction_s) << " | "
      << fixed(m.switches.mean, 1) << " (" << m.switches_min << "–" << m.switches_max << ") | "
      << (p ? std::to_string(p->switches) : "—") << " | " << fixed(m.grasps_tested.mean, 0) << " |\n";
  }
  s << "\n| problem | grasp selection m = ∞ ÷ m = 8 | paper |\n|---|---|---|\n";
  for (const auto& name : problems) {
    if (!t.ratios.count(name)) continue;
    const double r = t.ratios.at(name), pr = paperRatio(name);
    s << "| " << name << " | " << fixed(r, 2) << "× | " << (pr > 0 ? fixed(pr, 2) + "×" : "—") << " |\n";
  }
  s << "\nThe paper's claims on this run:\n\n";
  printClaims(s, t.claims, true);
  return s.str();
}

void benchTable1(const TableOptions& o) {
  mp::Table1Params params;
  params.runs = o.runs;
  params.validate();
  const BenchStore bs = openBenchStore(o.puzzle, o.robot, o.grasps, o.store, params.problems);
  const nlohmann::json prov = provenanceJson();
  if (!o.json)
    std::printf(
        "Paper Table I re-made: %d run(s) per problem and mode from zero learned costs (run r: seed r)\n"
        "store %s\n%s\n\n",
        o.runs, bs.file.c_str(), provenanceLine(prov).c_str());
  std::fflush(stdout);  // before the runs' progress on stderr
  mp::SolveBenchReport report;
  report.run = [&](const mp::BenchRun& r) {
    std::fprintf(stderr, "  %s m=%s run %d/%d: %s, selection %.3f s, extraction %.3f s, %d switch(es)\n",
                 r.problem.c_str(), mLabel(r.m).c_str(), r.run, o.runs, mp::toString(r.status), r.grasp_selection_s,
                 r.plan_extraction_s, r.switches);
  };
  const mp::Table1 t = mp::runTable1(bs.setup(), params, report);

  nlohmann::json cells = nlohmann::json::array(), records = nlohmann::json::array();
  for (const auto& c : t.cells) {
    nlohmann::json j = cellJson(c);
    j["paper"] = paperRowJson(mp::paperTable1Row(c.problem, c.m));
    cells.push_back(j);
    for (const auto& r : c.runs) records.push_back(runJson(r));
  }
  nlohmann::json ratios = nlohmann::json::object();
  for (const auto& [name, r] : t.ratios) ratios[name] = {{"ours", r}, {"paper", paperRatio(name)}};
  nlohmann::json seeds = nlohmann::json::array();
  for (int r = 1; r <= o.runs; ++r) seeds.push_back(r);
  nlohmann::json j = prov;
  j.update({{"table", "table1"},
            {"store", bs.file.string()},
            {"robot_file", bs.robot.file.string()},
            {"grasps_file", bs.robot.grasps.file.string()},
            {"runs", o.runs},
            {"seeds", seeds},
            {"similar_switches", {{"abs", params.similar_switches_abs}, {"rel", params.similar_switches_rel}}},
            {"min_selection_speedup", params.min_selection_speedup},
            {"cells", cells},
            {"ratio_all_over_8", ratios},
            {"claims", claimsJson(t.claims)},
            {"records", records}});
  const std::string md = table1Markdown(t, params.problems, prov, o.runs);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%-8s %3s %5s | %-16s %-12s | %-15s %-13s | %-15s %-13s | %-9s %5s | %6s\n", "problem", "m", "solved",
                "puzzle plan s", "paper", "grasp select s", "paper", "extraction s", "paper", "switches", "paper",
                "tested");
    for (const auto& c : t.cells) {
      const auto& m = c.summary;
      const auto* p = mp::paperTable1Row(c.problem, c.m);
      std::printf("%-8s %3s %3d/%-2d| %-16s %-12s | %-15s %-13s | %-15s %-13s | %4.1f %-4s %5s | %6.0f\n",
                  c.problem.c_str(), mLabel(c.m).c_str(), m.solved, m.runs, meanSdText(m.puzzle_plan_s, 4).c_str(),
                  p ? meanSdText(p->puzzle_plan_s, 2).c_str() : "-", meanSdText(m.grasp_selection_s).c_str(),
                  p ? meanSdText(p->grasp_selection_s, 2).c_str() : "-", meanSdText(m.plan_extraction_s).c_str(),
                  p ? meanSdText(p->plan_extraction_s, 2).c_str() : "-", m.switches.mean,
                  ("±" + fixed(m.switches.sd, 1)).c_str(), p ? std::to_string(p->switches).c_str() : "-",
                  m.grasps_tested.mean);
    }
    for (const auto& name : params.problems)
      if (t.ratios.count(name))
        std::printf("grasp selection m = all / m = 8: %-8s %.2fx   (paper %.2fx)\n", name.c_str(), t.ratios.at(name),
                    paperRatio(name));
    std::printf("\nThe paper's claims on this run:\n");
    printClaims(std::cout, t.claims, false);
    std::cout.flush();
  }
  if (!o.out.empty()) writeOut(o.out, "table1", j, md);
}

// ---------------------------------------------------------------- Table II

/// "A", "B", ...: runs that took the same object path share a letter (in order of
/// first use); "-" for an unsolved run.
std::vector<std::string> pathLabels(const std::vector<mp::Table2Run>& runs) {
  std::vector<std::string> labels;
  std::vector<const mp::BenchRun*> firsts;
  for (const auto& r : runs) {
    if (!r.result.solved()) {
      labels.push_back("-");
      continue;
    }
    std::size_t k = 0;
    while (k < firsts.size() && !mp::samePath(*firsts[k], r.result)) ++k;
    if (k == firsts.size()) firsts.push_back(&r.result);
    labels.push_back(std::string(1, char('A' + k % 26)));
  }
  return labels;
}

std::string joinTimes(const mp::BenchRun& r, int digits) {
  std::string s;
  for (const auto& a : r.attempts) s += (s.empty() ? "" : "; ") + fixed(a.object_s, digits);
  return s.empty() ? "—" : s;
}

std::string paperTimes(const mp::PaperTable2Run& p) {
  std::string s;
  for (int i = 0; i < p.paths; ++i) s += (i ? "; " : "") + fixed(p.puzzle_plan_s[i], 2);
  return s;
}

std::string vertexList(const mp::BenchRun& r) {
  std::string s;
  for (int v : r.path_vertices) s += (s.empty() ? "" : " ") + (v < 0 ? std::string("?") : std::to_string(v));
  return s;
}

std::string table2Markdown(const mp::Table2& t, const mp::Table2Params& params, const nlohmann::json& prov) {
  const auto labels = pathLabels(t.runs);
  std::ostringstream s;
  s << "Paper Table II re-made (`regrip bench table2`): " << t.runs.size() << " runs of `" << params.problem
    << "` with m = 8 and seed " << params.seed
    << " each, the learned costs kept from run to run (in memory, from zero), the obstacles of `"
    << params.obstacle_problem << "` in runs " << params.obstacle_first << "-" << params.obstacle_last << ". Made "
    << provenanceLine(prov) << ". Paper: a 2012 laptop (Intel i5-3210M, 2.5 GHz).\n\n";
  if (!t.scenes.same_ends) s << "Note: " << t.scenes.note << ".\n\n";
  s << "| run | obstacle | solved | puzzle plan per object path [s] | paper | grasp selection [s] | paper | plan "
       "extraction [s] | paper | switches | paper | grasps tested | path (length; vertices) | costs > 0 (vertices / "
       "edges) |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < t.runs.size(); ++i) {
    const auto& r = t.runs[i];
    const auto& b = r.result;
    const mp::PaperTable2Run* p = i < mp::kPaperTable2.size() ? &mp::kPaperTable2[i] : nullptr;
    s << "| " << r.run << " | " << (r.obstacle ? "yes" : "no") << " | " << (b.solved() ? "yes" : "no") << " | "
      << joinTimes(b, 4) << " | " << (p ? paperTimes(*p) : "—") << " | " << fixed(b.grasp_selection_s, 3) << " | "
      << (p ? fixed(p->grasp_selection_s, 2) : "—") << " | " << fixed(b.plan_extraction_s, 3) << " | "
      << (p ? fixed(p->plan_extraction_s, 2) : "—") << " | " << b.switches << " | "
      << (p ? std::to_string(p->switches) : "—") << " | " << b.grasps_tested << " | " << labels[i] << ": "
      << fixed(b.path_length, 3) << "; " << vertexList(b) << " | " << r.costs_after.vertices_nonzero << " / "
      << r.costs_after.edges_nonzero << " |\n";
  }
  s << "\nThe paper's observations on this run:\n\n";
  printClaims(s, t.claims, true);
  return s.str();
}

nlohmann::json costsJson(const mp::CostSummary& c) {
  return {{"vertices_nonzero", c.vertices_nonzero}, {"vertex_sum", c.vertex_sum}, {"vertex_max", c.vertex_max},
          {"edges_nonzero", c.edges_nonzero},       {"edge_sum", c.edge_sum},     {"edge_max", c.edge_max}};
}

void benchTable2(const TableOptions& o) {
  mp::Table2Params params;
  params.seed = o.seed;
  params.validate();
  const BenchStore bs = openBenchStore(o.puzzle, o.robot, o.grasps, o.store, {params.problem, params.obstacle_problem});
  const mp::Table2Scenes scenes = mp::table2Scenes(bs.puzzle.problems, params);
  const mp::BenchSetup setup = bs.setup();
  const mp::Table2Query query = mp::table2Query(setup, scenes, params);
  const nlohmann::json prov = provenanceJson();
  if (!o.json) {
    std::printf(
        "Paper Table II re-made: %d runs of %s, m = 8, seed %llu each; learned costs kept between runs (in memory, "
        "from zero; the store's are not read or written); obstacles of %s in runs %d-%d\nstore %s\n%s\n",
        params.runs, params.problem.c_str(), static_cast<unsigned long long>(params.seed),
        params.obstacle_problem.c_str(), params.obstacle_first, params.obstacle_last, bs.file.c_str(),
        provenanceLine(prov).c_str());
    if (!scenes.same_ends) std::printf("note: %s\n", scenes.note.c_str());
    std::printf("\n");
    std::fflush(stdout);  // before the runs' progress on stderr
  }
  auto report = [&](const mp::Table2Run& r) {
    std::fprintf(stderr, "  run %d%s: %s, %zu object path(s), selection %.3f s, extraction %.3f s, %d switch(es)\n",
                 r.run, r.obstacle ? " (obstacle)" : "", mp::toString(r.result.status), r.result.attempts.size(),
                 r.result.grasp_selection_s, r.result.plan_extraction_s, r.result.switches);
  };
  // Zero costs, not the store's: the table starts from nothing learned, and the
  // store is never written.
  const mp::Table2 t = mp::runTable2(scenes, roadmap::LearnedCosts::zeros(setup.graph), params, query, report);

  const auto labels = pathLabels(t.runs);
  nlohmann::json runs = nlohmann::json::array(), paper = nlohmann::json::array(), schedule = nlohmann::json::array();
  for (std::size_t i = 0; i < t.runs.size(); ++i) {
    nlohmann::json j = runJson(t.runs[i].result);
    j["obstacle"] = t.runs[i].obstacle;
    j["path_label"] = labels[i];
    j["costs_after"] = costsJson(t.runs[i].costs_after);
    runs.push_back(j);
    schedule.push_back({{"run", t.runs[i].run}, {"obstacle", t.runs[i].obstacle}});
  }
  for (const auto& p : mp::kPaperTable2)
    paper.push_back({{"run", p.run},
                     {"puzzle_plan_s", std::vector<double>(p.puzzle_plan_s.begin(), p.puzzle_plan_s.begin() + p.paths)},
                     {"grasp_selection_s", p.grasp_selection_s},
                     {"plan_extraction_s", p.plan_extraction_s},
                     {"grasp_switches", p.switches}});
  nlohmann::json j = prov;
  j.update({{"table", "table2"},
            {"store", bs.file.string()},
            {"robot_file", bs.robot.file.string()},
            {"grasps_file", bs.robot.grasps.file.string()},
            {"problem", params.problem},
            {"obstacle_problem", params.obstacle_problem},
            {"same_ends", scenes.same_ends},
            {"note", scenes.note},
            {"m", mLabel(params.base.loop.search.m)},
            {"seed", params.seed},
            {"seeds", std::vector<std::uint64_t>(t.runs.size(), params.seed)},
            {"schedule", schedule},
            {"runs", runs},
            {"paper", paper},
            {"claims", claimsJson(t.claims)}});
  const std::string md = table2Markdown(t, params, prov);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%3s %-8s %-6s | %-26s %-12s | %-9s %-6s | %-9s %-6s | %-3s %-5s | %-28s | %s\n", "run", "obstacle",
                "solved", "puzzle plan s, per path", "paper", "select s", "paper", "extract s", "paper", "sw", "paper",
                "path: length; vertices", "costs>0 v/e");
    for (std::size_t i = 0; i < t.runs.size(); ++i) {
      const auto& r = t.runs[i];
      const auto& b = r.result;
      const mp::PaperTable2Run* p = i < mp::kPaperTable2.size() ? &mp::kPaperTable2[i] : nullptr;
      std::printf("%3d %-8s %-6s | %-26s %-12s | %9.3f %-6s | %9.3f %-6s | %3d %-5s | %-28s | %d/%d\n", r.run,
                  r.obstacle ? "yes" : "no", b.solved() ? "yes" : "no", joinTimes(b, 4).c_str(),
                  p ? paperTimes(*p).c_str() : "-", b.grasp_selection_s,
                  p ? fixed(p->grasp_selection_s, 2).c_str() : "-", b.plan_extraction_s,
                  p ? fixed(p->plan_extraction_s, 2).c_str() : "-", b.switches,
                  p ? std::to_string(p->switches).c_str() : "-",
                  (labels[i] + ": " + fixed(b.path_length, 3) + "; " + vertexList(b)).c_str(),
                  r.costs_after.vertices_nonzero, r.costs_after.edges_nonzero);
    }
    std::printf("\nThe paper's observations on this run:\n");
    printClaims(std::cout, t.claims, false);
    std::cout.flush();
  }
  if (!o.out.empty()) writeOut(o.out, "table2", j, md);
}

}  // namespace

void addTableBenchCommands(CLI::App& bench) {
  static TableOptions o1, o2;
  auto* t1 = bench.add_subcommand(
      "table1", "paper Table I re-made: change, flip, dhook with m = all and m = 8, the paper's numbers and claims");
  addPuzzleOption(*t1, o1.puzzle);
  addRobotOption(*t1, o1.robot);
  addGraspsOption(*t1, o1.grasps);
  t1->add_option("--store", o1.store, "roadmap store with zones (default: the one `regrip solve` uses, built once)");
  t1->add_option("--runs", o1.runs, "runs per problem and mode; run r uses seed r")->capture_default_str();
  t1->add_flag("--json", o1.json, "print the table, the claims and every run as one JSON object");
  t1->add_option("--out", o1.out, "write table1.json, table1.md and the plots (table1.png, .svg) into this directory");
  t1->callback([] { benchTable1(o1); });

  auto* t2 = bench.add_subcommand(
      "table2", "paper Table II re-made: nine runs of change learning costs, the obstacle in runs 3-6, the claims");
  addPuzzleOption(*t2, o2.puzzle);
  addRobotOption(*t2, o2.robot);
  addGraspsOption(*t2, o2.grasps);
  t2->add_option("--store", o2.store,
                 "roadmap store with zones (default: the one `regrip solve` uses); its learned costs are neither "
                 "used nor changed");
  t2->add_option("--seed", o2.seed, "seed of every run (IK restarts, arm planning)")->capture_default_str();
  t2->add_flag("--json", o2.json, "print the runs, the paper's numbers and the claims as one JSON object");
  t2->add_option("--out", o2.out, "write table2.json, table2.md and the plots (table2.png, .svg) into this directory");
  t2->callback([] { benchTable2(o2); });
}

}  // namespace regrip::app
