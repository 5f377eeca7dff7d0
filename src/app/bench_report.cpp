#include "app/bench_report.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>

#include "app/commands.hpp"
#include "regrip/core/error.hpp"
#include "regrip/roadmap/store.hpp"

#ifndef REGRIP_VERSION
#define REGRIP_VERSION "unknown"
#endif
#ifndef REGRIP_SCRIPTS_DIR
#define REGRIP_SCRIPTS_DIR "scripts"
#endif

namespace regrip::app {

namespace mp = manipulation;

BenchStore openBenchStore(const std::string& puzzle_dir, const std::string& robot_file, const std::string& grasps_file,
                          const std::string& store, const std::vector<std::string>& problems) {
  scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(puzzle_dir));
  for (const auto& name : problems) scene::validateProblem(pz, pz.problems.get(name));  // bad input first
  grasps::PuzzleRobot robot = loadRobotOption(pz, robot_file, grasps_file);
  std::filesystem::path file = solveStoreOrDefault(store, pz, robot, 1);
  const auto rs = roadmap::RoadmapStore::open(file, pz.scene.geometryHash(), false);
  manipulation::QueryStore qs = manipulation::loadQueryStore(rs, pz, robot);
  return {std::move(pz), std::move(robot), std::move(file), std::move(qs)};
}

std::string mLabel(int m) { return m == 0 ? "all" : std::to_string(m); }

std::string meanSdText(const mp::MeanSd& s, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f ± %.*f", digits, s.mean, digits, s.sd);
  return b;
}

nlohmann::json meanSdJson(const mp::MeanSd& s) { return {{"mean", s.mean}, {"sd", s.sd}}; }

namespace {

template <class T>
nlohmann::json verdictsJson(const std::array<T, mp::kGraspVerdicts>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < mp::kGraspVerdicts; ++i)
    if (v[i] > 0) j[mp::toString(mp::GraspVerdict(i))] = v[i];
  return j;
}

nlohmann::json holdsJson(const std::vector<mp::Hold>& holds) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& h : holds) a.push_back({{"arm", h.arm}, {"grasp", h.grasp}, {"from", h.from}, {"to", h.to}});
  return a;
}

/// The first line of `file` starting with `key`, after the key and any ":= \t\"".
std::string fieldOf(const char* file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, key.size(), key) != 0) continue;
    std::string v = line.substr(key.size());
    const auto b = v.find_first_not_of(":= \t\"");
    const auto e = v.find_last_not_of(" \t\"");
    return b == std::string::npos ? "" : v.substr(b, e - b + 1);
  }
  return "";
}

}  // namespace

nlohmann::json attemptsJson(const std::vector<mp::PathAttempt>& attempts) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& p : attempts)
    a.push_back({{"puzzle_plan_s", p.object_s},
                 {"grasp_selection_s", p.search_s},
                 {"plan_extraction_s", p.extraction_s},
                 {"length", p.length},
                 {"search", mp::toString(p.search)},
                 {"dead_ends", p.dead_ends},
                 {"extraction_failures", p.extraction_failures},
                 {"grasps_tested", p.grasps_tested},
                 {"switches", p.switches},
                 {"grasp_checks", verdictsJson(p.verdicts)},
                 {"dead_end_at", p.dead_end_at},
                 {"solved", p.solved}});
  return a;
}

nlohmann::json runJson(const mp::BenchRun& r) {
  return {{"problem", r.problem},
          {"m", mLabel(r.m)},
          {"run", r.run},
          {"seed", r.seed},
          {"status", mp::toString(r.status)},
          {"solved", r.solved()},
          {"reason", r.reason},
          {"puzzle_plan_s", r.puzzle_plan_s},
          {"grasp_selection_s", r.grasp_selection_s},
          {"plan_extraction_s", r.plan_extraction_s},
          {"total_s", r.total_s},
          {"grasp_switches", r.switches},
          {"grasps_tested", r.grasps_tested},
          {"grasp_checks", verdictsJson(r.verdicts)},
          {"dead_ends", r.dead_ends},
          {"object_paths_tried", r.attempts.size()},
          {"attempts", attemptsJson(r.attempts)},
          {"path_vertices", r.path_vertices},
          {"path_length", r.path_length},
          {"verify_s", r.verify_s},
          {"verification", r.verification ? mp::toString(*r.verification) : "not_run"},
          {"verification_why", r.verification_why},
          {"plan_points", r.plan_points},
          {"plan_duration_s", r.plan_duration_s},
          {"holds", holdsJson(r.holds)}};
}

nlohmann::json cellJson(const mp::BenchCell& c) {
  const mp::CellSummary& s = c.summary;
  return {{"problem", c.problem},
          {"m", mLabel(c.m)},
          {"runs", s.runs},
          {"solved", s.solved},
          {"verified", s.verified},
          {"puzzle_plan_s", meanSdJson(s.puzzle_plan_s)},
          {"grasp_selection_s", meanSdJson(s.grasp_selection_s)},
          {"plan_extraction_s", meanSdJson(s.plan_extraction_s)},
          {"grasp_switches", meanSdJson(s.switches)},
          {"grasp_switches_range", {s.switches_min, s.switches_max}},
          {"grasps_tested", meanSdJson(s.grasps_tested)},
          {"dead_ends", meanSdJson(s.dead_ends)},
          {"object_paths_tried", meanSdJson(s.object_paths)},
          {"verify_s", meanSdJson(s.verify_s)},
          {"overhead", s.overhead},
          {"grasp_checks_mean", verdictsJson(s.verdicts_mean)}};
}

nlohmann::json provenanceJson() {
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  std::string os = fieldOf("/etc/os-release", "PRETTY_NAME");
  utsname u{};
  if (uname(&u) == 0) os += std::string(os.empty() ? "" : ", ") + u.sysname + " " + u.release;
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return {{"date", date},
          {"machine",
           {{"cores", std::thread::hardware_concurrency()},
            {"cpu", fieldOf("/proc/cpuinfo", "model name")},
            {"memory_gib", pages > 0 && page > 0 ? double(pages) * double(page) / (1024.0 * 1024 * 1024) : 0.0},
            {"os", os}}},
          {"regrip", REGRIP_VERSION}};
}

std::string provenanceLine(const nlohmann::json& p) {
  const auto& m = p["machine"];
  std::ostringstream s;
  s << p["date"].get<std::string>().substr(0, 10) << ", " << m["cores"].get<unsigned>() << " cores, "
    << m["cpu"].get<std::string>() << ", " << m["os"].get<std::string>() << ", regrip "
    << p["regrip"].get<std::string>();
  return s.str();
}

void writeTextFile(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const auto file = dir / name;
  std::ofstream out(file);
  out << text;
  if (!out) throw InputError(file.string(), "", "cannot write the file (--out)");
}

namespace {

std::string shellQuoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

void runPlotScript(const std::filesystem::path& dir, const std::string& json_name) {
  const std::filesystem::path script = std::filesystem::path(REGRIP_SCRIPTS_DIR) / "plot-bench";
  // python3 on the PATH, else Debian's (python3-matplotlib is a Debian package; a
  // pyenv or venv python3 first on the PATH may lack it).
  std::string python;
  for (const char* candidate : {"python3", "/usr/bin/python3"})
    if (std::system((std::string(candidate) + " -c 'import matplotlib' >/dev/null 2>&1").c_str()) == 0) {
      python = candidate;
      break;
    }
  const std::string args = shellQuoted(script.string()) + " " + shellQuoted((dir / json_name).string());
  if (python.empty() || !std::filesystem::exists(script)) {
    std::fprintf(stderr,
                 "plots not made: they need %s and python3 with matplotlib (Debian: apt-get install "
                 "python3-matplotlib, or scripts/install-deps); then run: python3 %s\n",
                 script.c_str(), args.c_str());
    return;
  }
  std::fflush(stdout);
  const std::string cmd = python + " " + args + " >&2";  // its one line goes with the other progress
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "plots not made: `%s` failed (see above)\n", cmd.c_str());
}

}  // namespace regrip::app
