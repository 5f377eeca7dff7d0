#pragma once
// What the manipulation benchmarks (bench solve, table1, table2) share: the
// store they run on, the JSON of runs and cells (docs/formats.md, "Benchmark
// records"; the object paths tried also for `regrip solve --json`), the machine
// and date a table was made on, the --out directory and its plots.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "regrip/grasps/setup.hpp"
#include "regrip/manipulation/bench.hpp"
#include "regrip/manipulation/store_setup.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app {

/// The puzzle, its robot and the store a benchmark runs on.
struct BenchStore {
  scene::Puzzle puzzle;
  grasps::PuzzleRobot robot;
  std::filesystem::path file;
  manipulation::QueryStore store;  ///< graph, zones; its learned costs are not used (runs start from zero)
  manipulation::BenchSetup setup() const { return {puzzle, robot, store.graph, store.zones}; }
};

/// Loads the puzzle (--puzzle), checks the named problems' starts and goals
/// (before any store is built), loads the robot of --robot with the grasp set of
/// --grasps (empty: the puzzle's own) -- the one place the benchmarks do, as
/// `regrip solve` does -- and opens --store, or without it the store `regrip solve`
/// uses for them, built once (solveStoreOrDefault).
/// @throws InputError for bad input.
BenchStore openBenchStore(const std::string& puzzle_dir, const std::string& robot_file, const std::string& grasps_file,
                          const std::string& store, const std::vector<std::string>& problems);

/// "8", "all".
std::string mLabel(int m);
/// "0.044 ± 0.005" with `digits` decimals.
std::string meanSdText(const manipulation::MeanSd& s, int digits = 3);

nlohmann::json meanSdJson(const manipulation::MeanSd& s);
/// Every object path tried, as `regrip solve --json` prints them under `attempts`.
nlohmann::json attemptsJson(const std::vector<manipulation::PathAttempt>& attempts);
/// One run as bench solve's record (without `bench`, `evaluation`, `threads`).
nlohmann::json runJson(const manipulation::BenchRun& r);
/// A cell's summary as bench solve's --json cell (without `evaluation`, `threads`).
nlohmann::json cellJson(const manipulation::BenchCell& c);

/// Where and when a table was made: `date` (UTC, ISO 8601), `machine` (`cores`,
/// `cpu` from /proc/cpuinfo, `memory_gib`, `os` from /etc/os-release and uname),
/// `regrip` (the version).
nlohmann::json provenanceJson();
/// "2026-12-16, 2 cores, AMD EPYC ..., Debian GNU/Linux 12": for titles.
std::string provenanceLine(const nlohmann::json& provenance);

/// Writes `text` to dir/name. @throws InputError naming the file when it cannot.
void writeTextFile(const std::filesystem::path& dir, const std::string& name, const std::string& text);

/// Runs scripts/plot-bench on dir/<json_name> (PNG and SVG beside it) when python3
/// with matplotlib is there; otherwise says on stderr how to make the plots. Never
/// throws: the tables are written either way.
void runPlotScript(const std::filesystem::path& dir, const std::string& json_name);

}  // namespace regrip::app
