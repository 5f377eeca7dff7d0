// regrip view: a self-contained HTML page of the scene, a roadmap and an object
// path or a whole two-arm plan (src/app/viewer/, viewer/, docs/viewer.md), and
// screenshots of it.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/viewer/page_writer.hpp"
#include "app/viewer/view_data.hpp"
#include "regrip/core/error.hpp"
#include "regrip/manipulation/plan_identity.hpp"
#include "regrip/plan/identity.hpp"
#include "regrip/plan/plan.hpp"

namespace regrip::app {

namespace {

struct ViewOptions {
  std::string puzzle, robot_file, grasps, store, problem, path, plan, out, png, at = "0", zone, frame = "scene";
  std::vector<std::string> joints;
  bool robot = false, no_robot = false;
  int width = 800, height = 600;
  int vertex = -1;
};

void view(const ViewOptions& o) {
  if (o.out.empty() && o.png.empty()) throw InputError("", "-o", "give -o OUT.html, --png FILE.png, or both");
  if (o.at != "start" && o.at != "goal") {
    char* end = nullptr;
    const double t = std::strtod(o.at.c_str(), &end);
    if (o.at.empty() || *end != '\0' || !std::isfinite(t) || t < 0)
      throw InputError("", "--at", "must be a time >= 0 [s], 'start' or 'goal', not '" + o.at + "'");
  }
  viewer::ViewInputs in;
  in.puzzle = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  if (!o.path.empty() && !o.plan.empty())
    throw InputError("", "--plan", "give --path (an object path) or --plan (a whole plan), not both");
  if (!o.path.empty()) in.path = viewer::readObjectPath(o.path);
  if (!o.plan.empty()) {
    in.plan = plan::readPlan(o.plan);
    in.plan_file = o.plan;
    // A plan for another scene or problem is bad input: name the plan file.
    try {
      plan::checkPuzzle(*in.plan, {in.puzzle.scene.name, in.puzzle.scene.geometryHash()});
    } catch (const InputError& e) {
      throw InputError(o.plan, e.field(), e.message());
    }
    try {
      (void)in.puzzle.problems.get(in.plan->problem);
    } catch (const InputError& e) {
      throw InputError(o.plan, "problem", e.message() + " (in " + e.file() + ")");
    }
    if (!o.problem.empty() && o.problem != in.plan->problem)
      throw InputError(o.plan, "problem",
                       "the plan is for problem '" + in.plan->problem + "', not '" + o.problem + "' (--problem)");
  }
  if (!o.problem.empty()) {
    in.problem = o.problem;
  } else if (in.path && !in.path->problem.empty()) {
    in.problem = in.path->problem;  // the path file names the problem it solves
  } else if (in.plan) {
    in.problem = in.plan->problem;  // the plan names the problem it solves
  }
  if (in.problem) (void)in.puzzle.problems.get(*in.problem);  // unknown name: InputError now
  if (!o.store.empty()) in.store = o.store;
  // The robot: drawn by default when the puzzle has a robot.yaml; --robot insists on
  // it, --robot FILE draws that robot file's instead (another placement), --no-robot
  // leaves it out (its arm and grasp names still label the zones).
  if (o.robot && o.no_robot) throw InputError("", "--robot", "give --robot or --no-robot, not both");
  const std::filesystem::path robot_file = grasps::puzzleRobotFile(in.puzzle, o.robot_file);
  const bool has_robot = !o.robot_file.empty() || std::filesystem::exists(robot_file);
  if (o.robot && !has_robot) throw InputError(robot_file.string(), "", "--robot: the puzzle has no robot.yaml");
  if (!o.grasps.empty() && !has_robot)
    throw InputError("", "--grasps", "needs the robot (the puzzle's robot.yaml or --robot FILE)");
  if (has_robot) {
    in.robot = loadRobotOption(in.puzzle, o.robot_file, o.grasps);
    in.show_robot = !o.no_robot;
  }
  if (in.plan && in.robot) {
    // A plan made with another robot file, placement or grasp set would be drawn
    // wrong: bad input naming the plan file, the field and the option to pass.
    try {
      plan::checkPlanIdentity(
          *in.plan, manipulation::planIdentity(in.puzzle, in.puzzle.problems.get(in.plan->problem), *in.robot));
    } catch (const InputError& e) {
      if (!e.file().empty()) throw;
      throw InputError(o.plan, e.field(), e.message());
    }
  }
  if (!o.joints.empty() && in.plan)
    throw InputError("", "--joints", "not with --plan (the plan gives the joints at every point)");
  if (!o.joints.empty()) {
    if (!in.robot || !in.show_robot)
      throw InputError("", "--joints", "needs the robot (the puzzle's robot.yaml, no --no-robot)");
    in.joints = viewer::parseJoints(*in.robot->model, o.joints);
  }
  in.zone = o.zone;
  in.frame = o.frame;
  in.vertex = o.vertex;

  const std::string page = viewer::renderPage(viewer::buildViewData(in));
  std::filesystem::path html = o.out;
  if (html.empty()) html = viewer::siblingTempPath(o.png, ".html");  // --png only: a temporary page
  viewer::writeFileAtomic(html, page);
  if (!o.out.empty()) std::printf("wrote %s (%zu KiB)\n", html.string().c_str(), page.size() / 1024);
  if (!o.png.empty()) {
    viewer::ScreenshotParams sp;
    sp.width = o.width;
    sp.height = o.height;
    sp.at = o.at;
    try {
      viewer::screenshot(html, o.png, sp);
    } catch (...) {
      if (o.out.empty()) std::filesystem::remove(html);
      throw;
    }
    if (o.out.empty()) std::filesystem::remove(html);
    std::printf("wrote %s (%dx%d, at %s)\n", o.png.c_str(), sp.width, sp.height, sp.at.c_str());
  }
}

}  // namespace

void addViewCommands(CLI::App& app) {
  static ViewOptions o;
  auto* v = app.add_subcommand(
      "view", "write a self-contained HTML page (three.js, no network) of the scene, a roadmap and an object path");
  addPuzzleOption(*v, o.puzzle);
  v->add_option("--problem", o.problem,
                "problem whose start and goal (and obstacles) to show; default: the path file's");
  v->add_option("--store", o.store, "roadmap store: show its vertices and edges, coloured by vertex cost");
  v->add_option("--path", o.path, "object path to animate: the JSON of `regrip plan object --json`");
  v->add_option("--plan", o.plan,
                "whole two-arm plan to play (regrip-plan/2, docs/formats.md): both arms, the object, who holds it; "
                "its problem is shown");
  // --robot alone insists on drawing the puzzle's robot (as before --robot took a file).
  static CLI::Option* robot = nullptr;
  robot = v->add_option("--robot", o.robot_file,
                        "draw the robot's collision bodies (the default when the puzzle has a robot.yaml); with FILE, "
                        "the robot of that robot file (docs/robot.md) instead of the puzzle's robot.yaml")
              ->expected(0, 1);
  v->add_flag("--no-robot", o.no_robot, "leave the robot out");
  addPackagePathOption(*v);
  addGraspsOption(*v, o.grasps);
  v->add_option("--joints", o.joints,
                "robot joints: ARM=q1,...,q7 (an arm's chain, base to tip) or JOINT=value (a URDF joint); "
                "repeatable; default: every arm at its home (groups.yaml)");
  v->add_option("--zone", o.zone,
                "ARM/GRASP: colour the roadmap by this grasp zone z(x, g) at load (needs a --store with zones); "
                "default: by vertex cost");
  v->add_option("--frame", o.frame,
                "what the camera frames at load: 'scene' (the scene and the path), 'roadmap' (also the roadmap) or "
                "'all' (also the robot)")
      ->capture_default_str()
      ->check(CLI::IsMember({"scene", "roadmap", "all"}));
  v->add_option("--vertex", o.vertex,
                "roadmap vertex to choose at load (its feasible grasps are listed; needs --store)")
      ->check(CLI::NonNegativeNumber);
  v->add_option("-o,--out", o.out, "output HTML file");
  v->add_option("--png", o.png, "also take a screenshot in headless Chromium into this PNG file");
  v->add_option("--at", o.at, "time on the timeline for --png [s] (with --plan: time_from_start), or 'start' / 'goal'")
      ->capture_default_str();
  v->add_option("--width", o.width, "--png width [px]")->capture_default_str()->check(CLI::Range(64, 4096));
  v->add_option("--height", o.height, "--png height [px]")->capture_default_str()->check(CLI::Range(64, 4096));
  v->callback([] {
    o.robot = robot->count() > 0;
    view(o);
  });
}

}  // namespace regrip::app
