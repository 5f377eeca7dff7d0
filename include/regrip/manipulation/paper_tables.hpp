#pragma once
// The paper's Tables I and II re-made (paper IV-B; docs/benchmarks.md, "Paper
// Table I", "Paper Table II"): the paper's numbers as data, the runs on our
// puzzle, robot and roadmap, and the paper's claims checked on what was measured.
// The claims are evaluated from the runs at run time, so they stay right when the
// planner or the learning rule changes.
#include <array>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "regrip/manipulation/bench.hpp"

namespace regrip::manipulation {

// ---------------------------------------------------------------- the paper's numbers

/// One row of the paper's Table I ("Averages, standard deviation for plan times,
/// and grasp switch count for the test problems"): 5 runs, no vertex costs kept,
/// on a 2012 laptop (Intel i5-3210M, 2.5 GHz).
struct PaperTable1Row {
  std::string_view problem;
  int m;  ///< 0: "no grasp suggestion" (m = infinity), 8: "first 8 of 24"
  MeanSd puzzle_plan_s, grasp_selection_s, plan_extraction_s;
  int switches;  ///< the paper gives one count, no sd; it includes the first grasp
};

/// The paper's Table I, verbatim (section IV-B).
inline constexpr std::array<PaperTable1Row, 6> kPaperTable1{{
    {"change", 0, {0.40, 0.04}, {6.50, 0.16}, {5.24, 0.59}, 2},
    {"flip", 0, {0.52, 0.02}, {15.63, 0.26}, {16.22, 0.97}, 7},
    {"dhook", 0, {0.51, 0.06}, {25.91, 1.46}, {26.48, 1.17}, 13},
    {"change", 8, {0.37, 0.02}, {3.25, 0.07}, {5.50, 0.42}, 2},
    {"flip", 8, {0.49, 0.01}, {6.71, 0.12}, {15.89, 1.00}, 7},
    {"dhook", 8, {0.48, 0.01}, {11.62, 0.35}, {24.45, 1.35}, 13},
}};

/// The row of `problem` and m, or nullptr.
const PaperTable1Row* paperTable1Row(std::string_view problem, int m);

/// One run of the paper's Table II ("Planning times and grasp switches for a
/// 'change hole' problem in a changing environment"; m = 8, vertex costs kept).
struct PaperTable2Run {
  int run;
  int paths;                            ///< puzzle plans attempted in the run
  std::array<double, 5> puzzle_plan_s;  ///< one per path (the first `paths`)
  double grasp_selection_s;             ///< over all paths of the run
  double plan_extraction_s;
  int switches;
};

/// The paper's Table II, verbatim (section IV-B). Runs 3-6 had the obstacle. The
/// paper prints the same numbers for grasp selection and plan extraction in runs
/// 4-9; they are copied as printed.
inline constexpr std::array<PaperTable2Run, 9> kPaperTable2{{
    {1, 1, {0.33}, 2.62, 5.04, 2},
    {2, 1, {0.33}, 2.51, 5.03, 2},
    {3, 5, {0.37, 0.35, 0.37, 0.35, 0.35}, 79.51, 13.46, 7},
    {4, 1, {0.39}, 9.31, 9.31, 5},
    {5, 1, {0.39}, 8.94, 8.94, 5},
    {6, 1, {0.43}, 8.40, 8.40, 5},
    {7, 1, {0.40}, 7.86, 7.86, 4},
    {8, 1, {0.42}, 7.75, 7.75, 4},
    {9, 1, {0.40}, 7.49, 7.49, 4},
}};

// ---------------------------------------------------------------- claims

enum class ClaimStatus {
  kHolds,
  kFails,
  kUndecided,  ///< what the claim is about was not measured (a run missing or unsolved)
};
const char* toString(ClaimStatus s);

/// One of the paper's claims, judged on our runs.
struct Claim {
  std::string id;         ///< stable key for the JSON, e.g. "solved_both_modes"
  std::string statement;  ///< the claim, with our definition of its terms
  ClaimStatus status = ClaimStatus::kUndecided;
  std::string detail;  ///< the numbers it was judged on
};

// ---------------------------------------------------------------- Table I

struct Table1Params {
  SolveParams base;  ///< loop.search.m is set per mode
  std::vector<std::string> problems{"change", "flip", "dhook"};
  int runs = 5;        ///< per problem and mode; run r uses seed r
  bool verify = true;  ///< re-check every found sequence (verifySequence)
  /// "Similar" switch counts in both modes: the means differ by at most
  /// `similar_switches_abs` switches or by at most `similar_switches_rel` of the
  /// larger mean (either suffices: 1 switch is a lot on 2, little on 13).
  double similar_switches_abs = 1.0;
  double similar_switches_rel = 0.25;
  /// "Twice as fast": mean grasp selection m = all ÷ m = 8 at least this.
  double min_selection_speedup = 2.0;
  /// @throws InputError naming the field for an invalid value.
  void validate() const;
};

struct Table1 {
  std::vector<BenchCell> cells;          ///< per problem: m = all, then m = 8 (the paper's order)
  std::map<std::string, double> ratios;  ///< grasp selection m = all ÷ m = 8 per problem
  std::vector<Claim> claims;
};

/// Runs the cells of Table I (runSolveBench with m = all and m = 8) and judges the claims.
/// @throws InputError for an unknown problem or an invalid start or goal, before any run.
Table1 runTable1(const BenchSetup& setup, const Table1Params& params, const SolveBenchReport& report = {});

/// The paper's Table I claims (IV-B: "All problems were solved, both by the m = ∞
/// and the m = 8 methods, with similar paths and grasp sequences"; "the grasp
/// selection process performs twice as fast") judged on `cells`:
/// solved_both_modes, similar_switches, selection_speedup.
std::vector<Claim> table1Claims(const std::vector<BenchCell>& cells, const Table1Params& params);

// ---------------------------------------------------------------- Table II

struct Table2Params {
  SolveParams base;  ///< the paper uses m = 8 (the default)
  std::string problem = "change";
  std::string obstacle_problem = "change_obstacle";  ///< whose obstacles runs 3-6 see
  int runs = 9;
  int obstacle_first = 3, obstacle_last = 6;  ///< runs with the obstacle (paper IV-B)
  std::uint64_t seed = 1;                     ///< every run's seed: runs differ only by costs and scene
  /// "Much faster" (runs 4-6 against run 3) means at most this fraction of run 3's
  /// time: a margin well above the spread of runs doing the same work (a few per
  /// cent, benchmarks.md §7), so noise never counts as learning. The paper's runs
  /// 4-6 took 0.19-0.20 of run 3's.
  double much_faster_fraction = 0.8;
  bool verify = true;
  /// Whether run `run` (1-based) has the obstacle.
  bool hasObstacle(int run) const { return run >= obstacle_first && run <= obstacle_last; }
  /// @throws InputError naming the field for an invalid value.
  void validate() const;
};

/// The two scenes of Table II. "All runs of this test use the same start/goal":
/// `blocked` is `problem` with `obstacle_problem`'s obstacles, or -- when the two
/// problems' starts or goals differ -- `obstacle_problem` itself, said in `note`.
struct Table2Scenes {
  scene::Problem plain, blocked;
  bool same_ends = true;
  std::string note;
};
/// @throws InputError for an unknown problem, or an obstacle problem without obstacles.
Table2Scenes table2Scenes(const scene::ProblemSet& problems, const Table2Params& params);

/// Run `run`'s query on `scene` (scenes.blocked when `obstacle`, else scenes.plain)
/// with the costs it learns in: the table kept from run to run. The real one is
/// table2Query; tests script one.
using Table2Query =
    std::function<BenchRun(int run, bool obstacle, const scene::Problem& scene, roadmap::LearnedCosts& costs)>;

/// The learned costs at a glance.
struct CostSummary {
  int vertices_nonzero = 0, edges_nonzero = 0;
  double vertex_sum = 0, vertex_max = 0, edge_sum = 0, edge_max = 0;
};
CostSummary summarizeCosts(const roadmap::LearnedCosts& costs);

struct Table2Run {
  int run = 0;
  bool obstacle = false;
  BenchRun result;
  CostSummary costs_after;  ///< the learned costs after this run
};

struct Table2 {
  Table2Scenes scenes;
  std::vector<Table2Run> runs;
  std::vector<Claim> claims;
  roadmap::LearnedCosts costs;  ///< after the last run (never written to a store here)
};

/// Runs 1..params.runs on one table of costs, starting from `costs` and kept
/// between runs (paper IV-B: "we keep vertex costs"), run r on `scenes.blocked`
/// when params.hasObstacle(r), else on `scenes.plain`; `report` after every run.
Table2 runTable2(const Table2Scenes& scenes, roadmap::LearnedCosts costs, const Table2Params& params,
                 const Table2Query& query, const std::function<void(const Table2Run&)>& report = {});

/// The real query: a ProblemBench on each scene (built here, so bad input is
/// refused before any run), every run with params.seed. The returned function
/// refers to what `setup` refers to: keep that alive.
/// @throws InputError when a scene's start or goal is invalid.
Table2Query table2Query(const BenchSetup& setup, const Table2Scenes& scenes, const Table2Params& params);

/// Whether two runs took the same object path (the same poses in order).
bool samePath(const BenchRun& a, const BenchRun& b);

/// The paper's Table II observations (IV-B) judged on `runs`, with the paper's
/// schedule (obstacle in runs 3-6 of 9) as the example:
/// - same_path_1_2: runs 1 and 2 take the same object path ("both runs produce the
///   same solution path"): the runs before the obstacle;
/// - several_paths_3: run 3 tries at least 2 object paths ("it attempts several
///   candidates"): the first run with the obstacle;
/// - faster_4_6: each of runs 4-6 takes less time than run 3 (puzzle plan + grasp
///   selection + plan extraction; "they are much faster");
/// - keeps_path_7_9: runs 7-9 take run 6's path, and it is not run 1's ("the robot
///   does not revert to the path from runs 1 and 2").
/// A claim whose runs are missing or unsolved is kUndecided.
std::vector<Claim> table2Claims(const std::vector<Table2Run>& runs, const Table2Params& params);

}  // namespace regrip::manipulation
