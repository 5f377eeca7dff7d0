#include "regrip/manipulation/paper_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "regrip/core/error.hpp"

namespace regrip::manipulation {

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

std::string mName(int m) { return m == 0 ? "all" : std::to_string(m); }

const BenchCell* findCell(const std::vector<BenchCell>& cells, const std::string& problem, int m) {
  for (const auto& c : cells)
    if (c.problem == problem && c.m == m) return &c;
  return nullptr;
}

/// The problems of `cells`, in the order they first appear.
std::vector<std::string> problemsOf(const std::vector<BenchCell>& cells) {
  std::vector<std::string> out;
  for (const auto& c : cells)
    if (std::find(out.begin(), out.end(), c.problem) == out.end()) out.push_back(c.problem);
  return out;
}

/// Folds per-problem verdicts: fails if any fails, else undecided if any is, else holds.
ClaimStatus fold(ClaimStatus a, ClaimStatus b) {
  if (a == ClaimStatus::kFails || b == ClaimStatus::kFails) return ClaimStatus::kFails;
  if (a == ClaimStatus::kUndecided || b == ClaimStatus::kUndecided) return ClaimStatus::kUndecided;
  return ClaimStatus::kHolds;
}

void appendDetail(Claim& c, const std::string& part) {
  if (!c.detail.empty()) c.detail += "; ";
  c.detail += part;
}

}  // namespace

const PaperTable1Row* paperTable1Row(std::string_view problem, int m) {
  for (const auto& row : kPaperTable1)
    if (row.problem == problem && row.m == m) return &row;
  return nullptr;
}

const char* toString(ClaimStatus s) {
  switch (s) {
    case ClaimStatus::kHolds:
      return "holds";
    case ClaimStatus::kFails:
      return "fails";
    case ClaimStatus::kUndecided:
      return "undecided";
  }
  return "?";
}

// ---------------------------------------------------------------- Table I

void Table1Params::validate() const {
  base.validate();
  if (runs < 1) throw InputError("", "--runs", "must be at least 1");
  if (problems.empty()) throw InputError("", "problems", "give at least one problem");
  if (!(similar_switches_abs >= 0) || !(similar_switches_rel >= 0))
    throw InputError("", "similar_switches", "must be non-negative");
  if (!(min_selection_speedup > 0)) throw InputError("", "min_selection_speedup", "must be positive");
}

Table1 runTable1(const BenchSetup& setup, const Table1Params& params, const SolveBenchReport& report) {
  params.validate();
  SolveBenchParams sb;
  sb.base = params.base;
  sb.problems = params.problems;
  sb.ms = {0, 8};  // the paper's order: "no grasp suggestion" first
  sb.runs = params.runs;
  sb.verify = params.verify;
  Table1 t;
  t.cells = runSolveBench(setup, sb, report);
  t.ratios = selectionRatios(t.cells, 8);
  t.claims = table1Claims(t.cells, params);
  return t;
}

std::vector<Claim> table1Claims(const std::vector<BenchCell>& cells, const Table1Params& params) {
  Claim solved{"solved_both_modes",
               "every problem solved in every run, with m = all and with m = 8 (paper: \"All problems were solved, "
               "both by the m = inf and the m = 8 methods\")",
               ClaimStatus::kHolds, ""};
  Claim similar{"similar_switches",
                fmt("similar grasp switch counts in both modes: the means differ by at most %.3g switch(es) or by "
                    "at most %.0f %% of the larger (paper: \"with similar paths and grasp sequences\")",
                    params.similar_switches_abs, 100 * params.similar_switches_rel),
                ClaimStatus::kHolds, ""};
  Claim faster{"selection_speedup",
               fmt("grasp selection with m = 8 at least %.3gx faster than with m = all (means; paper: \"performs "
                   "twice as fast\")",
                   params.min_selection_speedup),
               ClaimStatus::kHolds, ""};
  const auto problems = problemsOf(cells);
  if (problems.empty())
    for (Claim* c : {&solved, &similar, &faster}) c->status = ClaimStatus::kUndecided;
  for (const auto& name : problems) {
    const BenchCell* all = findCell(cells, name, 0);
    const BenchCell* m8 = findCell(cells, name, 8);
    // solved in both modes
    for (const BenchCell* c : {all, m8}) {
      if (!c) {
        solved.status = fold(solved.status, ClaimStatus::kUndecided);
        continue;
      }
      const bool ok = c->summary.runs > 0 && c->summary.solved == c->summary.runs;
      solved.status = fold(solved.status, ok ? ClaimStatus::kHolds : ClaimStatus::kFails);
      appendDetail(solved, name + " m=" + mName(c->m) + ": " + std::to_string(c->summary.solved) + "/" +
                               std::to_string(c->summary.runs));
    }
    // similar switches (over the solved runs of each mode)
    if (!all || !m8 || all->summary.solved == 0 || m8->summary.solved == 0) {
      similar.status = fold(similar.status, ClaimStatus::kUndecided);
      appendDetail(similar, name + ": no solved runs in a mode");
    } else {
      const double a = all->summary.switches.mean, b = m8->summary.switches.mean;
      const double diff = std::abs(a - b);
      const bool ok = diff <= params.similar_switches_abs || diff <= params.similar_switches_rel * std::max(a, b);
      similar.status = fold(similar.status, ok ? ClaimStatus::kHolds : ClaimStatus::kFails);
      appendDetail(similar, name + fmt(": %.1f vs %.1f", a, b));
    }
    // speed-up of grasp selection
    if (!all || !m8 || all->summary.solved == 0 || m8->summary.solved == 0 ||
        !(m8->summary.grasp_selection_s.mean > 0)) {
      faster.status = fold(faster.status, ClaimStatus::kUndecided);
      appendDetail(faster, name + ": not measured");
    } else {
      const double ratio = all->summary.grasp_selection_s.mean / m8->summary.grasp_selection_s.mean;
      faster.status =
          fold(faster.status, ratio >= params.min_selection_speedup ? ClaimStatus::kHolds : ClaimStatus::kFails);
      appendDetail(faster, name + fmt(": %.2fx", ratio));
    }
  }
  return {solved, similar, faster};
}

// ---------------------------------------------------------------- Table II

void Table2Params::validate() const {
  base.validate();
  if (runs < 1) throw InputError("", "runs", "must be at least 1");
  if (obstacle_first < 1 || obstacle_last < obstacle_first)
    throw InputError("", "obstacle runs", "need 1 <= first <= last");
  if (seed == 0) throw InputError("", "--seed", "must be positive (OMPL ignores seed 0)");
  if (!(much_faster_fraction > 0 && much_faster_fraction <= 1))
    throw InputError("", "much_faster_fraction", "must be in (0, 1]");
}

Table2Scenes table2Scenes(const scene::ProblemSet& problems, const Table2Params& params) {
  const scene::Problem& plain = problems.get(params.problem);
  const scene::Problem& obst = problems.get(params.obstacle_problem);
  if (obst.obstacles.empty())
    throw InputError(problems.file, "problems." + params.obstacle_problem + ".obstacles",
                     "Table II needs a problem with obstacles for runs " + std::to_string(params.obstacle_first) + "-" +
                         std::to_string(params.obstacle_last));
  auto same = [](const Configuration& a, const Configuration& b) {
    return a.p == b.p && (a.q.coeffs() == b.q.coeffs() || a.q.coeffs() == -b.q.coeffs());
  };
  Table2Scenes s;
  s.plain = plain;
  s.same_ends = same(plain.start, obst.start) && same(plain.goal, obst.goal);
  if (s.same_ends) {
    s.blocked = plain;
    s.blocked.obstacles = obst.obstacles;
  } else {
    s.blocked = obst;
    s.note = "the start or goal of '" + obst.name + "' differs from '" + plain.name +
             "': the runs with the obstacle use '" + obst.name + "' as it is";
  }
  return s;
}

CostSummary summarizeCosts(const roadmap::LearnedCosts& costs) {
  CostSummary s;
  for (double c : costs.vertex) {
    s.vertices_nonzero += c > 0;
    s.vertex_sum += c;
    s.vertex_max = std::max(s.vertex_max, c);
  }
  for (double c : costs.edge) {
    s.edges_nonzero += c > 0;
    s.edge_sum += c;
    s.edge_max = std::max(s.edge_max, c);
  }
  return s;
}

Table2 runTable2(const Table2Scenes& scenes, roadmap::LearnedCosts costs, const Table2Params& params,
                 const Table2Query& query, const std::function<void(const Table2Run&)>& report) {
  params.validate();
  Table2 t;
  t.scenes = scenes;
  for (int r = 1; r <= params.runs; ++r) {
    Table2Run run;
    run.run = r;
    run.obstacle = params.hasObstacle(r);
    run.result = query(r, run.obstacle, run.obstacle ? scenes.blocked : scenes.plain, costs);  // one table, kept
    run.costs_after = summarizeCosts(costs);
    if (report) report(run);
    t.runs.push_back(std::move(run));
  }
  t.claims = table2Claims(t.runs, params);
  t.costs = std::move(costs);
  return t;
}

Table2Query table2Query(const BenchSetup& setup, const Table2Scenes& scenes, const Table2Params& params) {
  // Built once per scene (worlds, grasp checker), shared by the runs.
  auto plain = std::make_shared<ProblemBench>(setup, scenes.plain);
  auto blocked = std::make_shared<ProblemBench>(setup, scenes.blocked);
  const SolveParams base = params.base;
  const std::uint64_t seed = params.seed;
  const bool verify = params.verify;
  return [=](int run, bool obstacle, const scene::Problem&, roadmap::LearnedCosts& costs) {
    return (obstacle ? *blocked : *plain).run(costs, base, run, seed, verify);
  };
}

bool samePath(const BenchRun& a, const BenchRun& b) {
  if (!a.solved() || !b.solved() || a.path.size() != b.path.size()) return false;
  for (std::size_t i = 0; i < a.path.size(); ++i)
    if (!(a.path[i].p == b.path[i].p) || !(a.path[i].q.coeffs() == b.path[i].q.coeffs())) return false;
  return true;
}

std::vector<Claim> table2Claims(const std::vector<Table2Run>& runs, const Table2Params& params) {
  auto at = [&](int r) -> const Table2Run* {
    for (const auto& x : runs)
      if (x.run == r) return &x;
    return nullptr;
  };
  auto solvedAt = [&](int r) { return at(r) && at(r)->result.solved(); };
  auto stages = [](const BenchRun& b) { return b.puzzle_plan_s + b.grasp_selection_s + b.plan_extraction_s; };
  // Judges runs from..to one by one (`judge` gives the run's verdict and its detail);
  // a missing or unsolved run leaves the claim undecided.
  auto eachRun = [&](Claim& c, int from, int to,
                     const std::function<ClaimStatus(const BenchRun&, std::string&)>& judge) {
    for (int r = from; r <= to; ++r) {
      std::string d = "not solved";
      c.status = fold(c.status, solvedAt(r) ? judge(at(r)->result, d) : ClaimStatus::kUndecided);
      appendDetail(c, "run " + std::to_string(r) + ": " + d);
    }
  };
  const int first = params.obstacle_first, last = params.obstacle_last;
  const std::string before = "runs 1-" + std::to_string(first - 1);
  std::vector<Claim> out;

  // Runs before the obstacle take one path.
  {
    Claim c{"same_path_1_2",
            "the runs before the obstacle take the same object path (paper: runs 1 and 2 \"produce "
            "the same solution path\")",
            ClaimStatus::kUndecided, ""};
    if (first >= 3) {
      bool all = true, same = true;
      for (int r = 1; r < first; ++r) {
        all = all && solvedAt(r);
        if (all && r > 1) same = same && samePath(at(1)->result, at(r)->result);
      }
      if (all) {
        c.status = same ? ClaimStatus::kHolds : ClaimStatus::kFails;
        c.detail = before + (same ? ": one path" : ": different paths");
      } else {
        c.detail = before + ": not all solved";
      }
    } else {
      c.detail = "fewer than two runs before the obstacle";
    }
    out.push_back(c);
  }
  // The first run with the obstacle tries several object paths.
  {
    Claim c{"several_paths_3",
            "the first run with the obstacle tries at least 2 object paths (paper, run 3: \"it "
            "attempts several candidates\")",
            ClaimStatus::kUndecided, ""};
    if (const Table2Run* r = at(first)) {
      const int n = int(r->result.attempts.size());
      c.status = n >= 2 ? ClaimStatus::kHolds : ClaimStatus::kFails;
      c.detail = "run " + std::to_string(first) + ": " + std::to_string(n) + " object path(s)";
    } else {
      c.detail = "run " + std::to_string(first) + " not made";
    }
    out.push_back(c);
  }
  // The later runs with the obstacle are faster than the first.
  {
    Claim c{"faster_4_6",
            "each later run with the obstacle takes at most " + fmt("%.0f", 100 * params.much_faster_fraction) +
                " % of the first one's time, puzzle plan + grasp selection + plan extraction (paper, runs 4-6: \"they "
                "are much faster\")",
            ClaimStatus::kUndecided, ""};
    if (solvedAt(first) && last > first) {
      const double t0 = stages(at(first)->result);
      c.status = ClaimStatus::kHolds;
      c.detail = fmt("run %.0f: %.3f s", first, t0);
      eachRun(c, first + 1, last, [&](const BenchRun& b, std::string& d) {
        d = fmt("%.3f s", stages(b));
        return stages(b) <= params.much_faster_fraction * t0 ? ClaimStatus::kHolds : ClaimStatus::kFails;
      });
    } else {
      c.detail = "run " + std::to_string(first) + " not solved, or no later run with the obstacle";
    }
    out.push_back(c);
  }
  // With the obstacle gone, the learned path is kept.
  {
    Claim c{"keeps_path_7_9",
            "the runs after the obstacle is removed take the path of the last run with it, not the first run's "
            "(paper, runs 7-9: \"The robot does not revert to the path from runs 1 and 2\")",
            ClaimStatus::kUndecided, ""};
    const int after = int(runs.size());
    if (solvedAt(last) && solvedAt(1) && after > last) {
      const bool learned = !samePath(at(last)->result, at(1)->result);
      c.status = learned ? ClaimStatus::kHolds : ClaimStatus::kFails;
      if (!learned) c.detail = "run " + std::to_string(last) + " took run 1's path: no detour learned";
      eachRun(c, last + 1, after, [&](const BenchRun& b, std::string& d) {
        const bool kept = samePath(b, at(last)->result);
        d = kept                         ? "run " + std::to_string(last) + "'s path"
            : samePath(b, at(1)->result) ? "run 1's path"
                                         : "another path";
        return kept ? ClaimStatus::kHolds : ClaimStatus::kFails;
      });
    } else {
      c.detail = "runs 1 and " + std::to_string(last) + " solved and a run after them needed";
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace regrip::manipulation
