#pragma once
// Benchmark runs of the manipulation level (docs/benchmarks.md, "Manipulation
// level", "Paper Table I", "Paper Table II"): one query measured as a record --
// the paper's three stage times, the search's counts, every object path tried,
// the path taken, optionally the time to verify the sequence found -- and cells
// of runs per problem and m, each run from zero learned costs (paper Table I).
// `regrip bench solve`, `bench table1` and `bench table2` print and write what
// these return; the records' formats are the app's.
//
// Not thread safe: a run reseeds OMPL's global generator (arm planning).
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "regrip/grasps/setup.hpp"
#include "regrip/grasps/suggestions.hpp"
#include "regrip/manipulation/solve.hpp"
#include "regrip/manipulation/verify_sequence.hpp"
#include "regrip/roadmap/graph.hpp"
#include "regrip/roadmap/learned_costs.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::manipulation {

/// Mean and sample standard deviation (n - 1 in the denominator; sd 0 for fewer
/// than two values, both 0 for none). The paper's Table I gives these.
struct MeanSd {
  double mean = 0, sd = 0;
};
MeanSd meanSd(const std::vector<double>& values);

/// What every run of a benchmark shares: the puzzle, its robot, the store's
/// roadmap and zones. References: the caller keeps them alive.
struct BenchSetup {
  const scene::Puzzle& puzzle;
  const grasps::PuzzleRobot& robot;
  const roadmap::Graph& graph;
  const grasps::ZoneTable& zones;
};

/// One measured query.
struct BenchRun {
  std::string problem;     ///< the problem's name (a scene of Table II is named as its problem)
  int m = 8;               ///< grasps tested first per selection (0: all, the paper's m = infinity)
  int run = 0;             ///< 1-based index in its cell or schedule
  std::uint64_t seed = 0;  ///< IK restarts and OMPL (arm planning)
  QueryStatus status = QueryStatus::kNoObjectPath;
  std::string reason;  ///< when not solved
  /// The paper's three stages over all object paths, and the whole query [s].
  double puzzle_plan_s = 0, grasp_selection_s = 0, plan_extraction_s = 0, total_s = 0;
  int switches = 0, grasps_tested = 0, dead_ends = 0;
  std::array<int, kGraspVerdicts> verdicts{};  ///< grasp checks' answers over all paths (index: GraspVerdict)
  std::vector<PathAttempt> attempts;           ///< every object path tried, in order
  /// The object path taken (start, roadmap vertices..., goal), when solved.
  std::vector<Configuration> path;
  /// The roadmap vertex of each inner point of `path` (-1 where none is at that
  /// exact pose): the route, for people to compare runs.
  std::vector<int> path_vertices;
  double path_length = 0;  ///< metric length of `path` [metric units]
  std::vector<Hold> holds;
  std::size_t plan_points = 0;
  double plan_duration_s = 0;  ///< of the plan's motion [s]
  /// The found sequence re-checked (verifySequence), when asked and solved.
  std::optional<VerifyStatus> verification;
  std::string verification_why;
  double verify_s = 0;
  bool solved() const { return status == QueryStatus::kSolved; }
};

/// Queries of one problem as benchmark runs: the problem's worlds and grasp
/// checker are built once (for the verification; solve builds its own).
class ProblemBench {
 public:
  /// @throws InputError when the problem's start or goal is invalid.
  ProblemBench(const BenchSetup& setup, const scene::Problem& problem);
  ~ProblemBench();
  ProblemBench(const ProblemBench&) = delete;
  ProblemBench& operator=(const ProblemBench&) = delete;

  /// One query on `costs` (bumped and unbumped in place: pass a fresh copy for a
  /// run from zero, the same table for runs that learn), seeded with `seed`
  /// (params.model.seed, and OMPL's generator reseeded, so a run gives the same plan
  /// alone or after others). `verify`: re-check a found sequence and time that.
  BenchRun run(roadmap::LearnedCosts& costs, SolveParams params, int run, std::uint64_t seed, bool verify) const;

  const scene::Problem& problem() const { return problem_; }

 private:
  struct Checking;
  BenchSetup setup_;        // references to what the caller keeps alive
  scene::Problem problem_;  // a copy: a Table II scene is made by the caller
  std::unique_ptr<Checking> checking_;
};

/// A cell's runs summarised over the solved ones (an unsolved run has no
/// sequence, and its stage times measure a failure); `solved` says how many.
struct CellSummary {
  int runs = 0, solved = 0, verified = 0;
  MeanSd puzzle_plan_s, grasp_selection_s, plan_extraction_s, switches, grasps_tested, dead_ends, object_paths,
      verify_s;
  int switches_min = 0, switches_max = 0;
  std::array<double, kGraspVerdicts> verdicts_mean{};
  double overhead = 0;  ///< mean grasp selection / mean verification (0 when nothing was verified)
};
CellSummary summarizeCell(const std::vector<BenchRun>& runs);

/// The runs of one problem and m.
struct BenchCell {
  std::string problem;
  int m = 8;
  std::vector<BenchRun> runs;
  CellSummary summary;
};

struct SolveBenchParams {
  SolveParams base;  ///< loop.search.m is set per cell, model.seed per run
  std::vector<std::string> problems{"change", "flip", "dhook", "change_obstacle"};
  std::vector<int> ms{8, 0};  ///< 0: all
  int runs = 5;               ///< per cell; run r uses seed r (OMPL ignores seed 0)
  bool verify = true;         ///< re-check every found sequence (verifySequence) and time it
  /// @throws InputError naming the field (--runs, --m, --problem) for an invalid value.
  void validate() const;
};

/// Progress: after every run, and after every cell.
struct SolveBenchReport {
  std::function<void(const BenchRun&)> run;
  std::function<void(const BenchCell&)> cell;
};

/// Per problem (in order) and m, runs 1..runs, each from zero learned costs:
/// "in this test we do not store vertex costs from one run to another" (paper
/// IV-B, Table I).
/// @throws InputError for an unknown problem or an invalid start or goal, before any run.
std::vector<BenchCell> runSolveBench(const BenchSetup& setup, const SolveBenchParams& params,
                                     const SolveBenchReport& report = {});

/// Mean grasp selection with m = all ÷ with m = `m_small`, per problem whose two
/// cells exist and whose m_small mean is positive (paper Table I, "twice as fast").
std::map<std::string, double> selectionRatios(const std::vector<BenchCell>& cells, int m_small = 8);

}  // namespace regrip::manipulation
