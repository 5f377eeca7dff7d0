// regrip grasps generate-ring: a grasp set of the puzzle's ring from its parameters
// (grasps/ring_grasps.hpp); regrip grasps generate: antipodal grasps sampled on any
// object's mesh (grasps/antipodal.hpp). Both write the grasp-set format, checked by
// the touch check first, so that every command can use the file with --grasps FILE.
#include <algorithm>
#include <cstdio>

#include "app/commands.hpp"
#include "regrip/core/error.hpp"
#include "regrip/grasps/antipodal.hpp"
#include "regrip/grasps/ring_grasps.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/grasps/touch.hpp"

namespace regrip::app {

namespace {

struct GenerateRingOptions {
  std::string puzzle, out;
  int per_arm = 0, points_along = 12;
  std::vector<double> rolls{0};
  double first_deg = 25, last_deg = 335;
};

void generateRing(const GenerateRingOptions& o) {
  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  const grasps::PuzzleRobot robot = grasps::loadPuzzleRobot(pz, {}, {}, grasps::PuzzleGrasps::kSkip);
  grasps::RingGraspParams p = grasps::ringGraspParamsFor(pz);
  p.arms.clear();
  for (const auto& arm : robot.model->arms()) p.arms.push_back(arm.name);
  p.first_deg = o.first_deg;
  p.last_deg = o.last_deg;
  p.points_along = o.points_along;
  p.rolls_deg = o.rolls;
  try {
    if (o.per_arm > 0) p = grasps::ringGraspsPerArm(p, o.per_arm);
    grasps::GraspSet set = grasps::makeRingGraspSet(p);
    set.file = o.out;
    grasps::validateGraspSet(set, *robot.model);
    // A roll other than 0 or 180 closes the fingers along the tube: refused here, not at the next load.
    grasps::requireTouch(grasps::checkTouch(set, *robot.model, pz.scene.movable.shape), set, *robot.model);
    char head[256];
    std::snprintf(head, sizeof head,
                  "Made by `regrip grasps generate-ring`: %d points along the ring from %g to %g deg x {aligned, "
                  "side} x %zu roll(s),\non the centre circle of radius %g m (docs/robot.md, \"grasps.yaml\").",
                  p.points_along, p.first_deg, p.last_deg, p.rolls_deg.size(), p.radius);
    grasps::writeGraspSet(set, o.out, head);
    std::printf("%s: %zu grasps (%zu per arm)\n", o.out.c_str(), set.grasps.size(),
                set.forArm(robot.model->arms().front().name).size());
  } catch (const InputError& e) {
    // The parameters' fields are the command's options.
    if (!e.file().empty()) throw;
    std::string option = e.field() == "first_deg" ? "first" : e.field();
    std::replace(option.begin(), option.end(), '_', '-');
    throw InputError("", "--" + option, e.message());
  }
}

struct GenerateOptions {
  std::string puzzle, robot, object, out;
  grasps::AntipodalParams params;
};

/// The scene object named `name` (empty: the movable one).
const scene::SceneObject& sceneObject(const scene::Puzzle& pz, const std::string& name) {
  if (name.empty() || name == pz.scene.movable.name) return pz.scene.movable;
  std::string names = pz.scene.movable.name;
  for (const auto& o : pz.scene.fixed) {
    if (o.name == name) return o;
    names += ", " + o.name;
  }
  throw InputError("", "--object", "the scene has no object '" + name + "' (it has " + names + ")");
}

void generate(const GenerateOptions& o) {
  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  // The puzzle's own grasp set is not read: it may be missing, or be the one that does not fit.
  const grasps::PuzzleRobot robot =
      grasps::loadPuzzleRobot(pz, o.robot, packagePathOption(), grasps::PuzzleGrasps::kSkip);
  const scene::SceneObject& object = sceneObject(pz, o.object);
  grasps::AntipodalResult r;
  grasps::AntipodalParams params = o.params;
  // Progress on stderr, so a long run says how far it is (stdout stays the report).
  params.progress = [&](const grasps::AntipodalResult& so_far) {
    std::fprintf(stderr, "  %d surface points, %zu grasps (%.0f s)\n", so_far.samples, so_far.set.grasps.size(),
                 so_far.seconds);
  };
  try {
    r = grasps::sampleAntipodalGrasps(*robot.model, *object.shape.mesh, object.name, params);
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    std::string option = e.field() == "friction_half_angle_deg" ? "friction-deg"
                         : e.field() == "time_budget_s"         ? "time-budget"
                                                                : e.field();
    std::replace(option.begin(), option.end(), '_', '-');
    throw InputError("", "--" + option, e.message());
  }
  std::printf(
      "%s '%s' (%zu triangles): %d surface points, %d not antipodal within %g deg, %d no exit, %d too wide "
      "or narrow, %d without a clear approach, %d duplicate candidates\n",
      object.shape_type.c_str(), object.name.c_str(), object.shape.mesh->triangleCount(), r.samples, r.not_antipodal,
      o.params.friction_half_angle_deg, r.no_exit, r.width_refused, r.no_approach, r.duplicates);
  if (r.status == grasps::AntipodalResult::Status::kTimeBudget)
    std::fprintf(stderr, "note: stopped at the time budget (%.0f s, --time-budget) with %zu grasps\n",
                 o.params.time_budget_s, r.set.grasps.size());
  if (r.set.grasps.empty()) {
    // Why, naming what to change: an option, or the groups file's tool frame.
    const grasps::NoGraspReason why = grasps::whyNoGrasp(r, o.params);
    const bool tool = why.field.rfind("arms", 0) == 0;
    throw InputError(tool ? robot.model->groupsFile().string() : "", why.field,
                     "no grasp found on '" + object.name + "': " + why.what);
  }
  grasps::GraspSet& set = r.set;
  set.file = o.out;
  grasps::validateGraspSet(set, *robot.model);
  const grasps::TouchReport touch = grasps::checkTouch(set, *robot.model, object.shape);
  grasps::requireTouch(touch, set, *robot.model);
  char head[320];
  std::snprintf(
      head, sizeof head,
      "Made by `regrip grasps generate --object %s --count %d --seed %llu`: antipodal parallel-jaw grasps\n"
      "(friction cone half-angle %g deg, %d approaches about each axis; docs/robot.md, \"Generated grasp sets\").",
      object.name.c_str(), o.params.count, static_cast<unsigned long long>(o.params.seed),
      o.params.friction_half_angle_deg, o.params.approaches);
  grasps::writeGraspSet(set, o.out, head);
  std::printf("%s: %zu grasps%s; touch check: %zu grasp-arm pairs touching, largest gap %.2f mm, deepest %.2f mm\n",
              o.out.c_str(), set.grasps.size(),
              r.status == grasps::AntipodalResult::Status::kFewer ? " (fewer than --count: the samples ran out)" : "",
              touch.checks.size(), touch.maxGap() * 1e3, touch.maxDepth() * 1e3);
}

}  // namespace

void addGraspsGenerateCommand(CLI::App& grasps) {
  static GenerateOptions a;
  auto* ga = grasps.add_subcommand(
      "generate", "write a grasp set of antipodal parallel-jaw grasps sampled on a scene object's mesh");
  addPuzzleOption(*ga, a.puzzle);
  addRobotOption(*ga, a.robot);
  ga->add_option("--object", a.object, "the scene object (default: the movable one)");
  ga->add_option("-o,--out", a.out, "the grasp-set file to write")->required();
  ga->add_option("--count", a.params.count, "grasps to find")->capture_default_str();
  ga->add_option("--seed", a.params.seed, "seed of the surface samples")->capture_default_str();
  ga->add_option("--samples", a.params.max_samples, "surface points to try at most (0: 100 x count)")
      ->capture_default_str();
  ga->add_option("--friction-deg", a.params.friction_half_angle_deg, "friction cone half-angle [deg]")
      ->capture_default_str();
  ga->add_option("--time-budget", a.params.time_budget_s, "stop after this many seconds with what was found (0: none)")
      ->capture_default_str();
  ga->add_option("--approaches", a.params.approaches, "approach directions about each grasp axis")
      ->capture_default_str();
  ga->callback([] { generate(a); });

  static GenerateRingOptions o;
  auto* g = grasps.add_subcommand(
      "generate-ring", "write a grasp set of the ring: points along it x {aligned, side} x rolls about the approach");
  addPuzzleOption(*g, o.puzzle);
  g->add_option("-o,--out", o.out, "the grasp-set file to write")->required();
  g->add_option("--per-arm", o.per_arm,
                "grasps per arm (24: the bundled layout; from 48 on: per-arm / 4 points, rolls 0 and 180); "
                "overrides --points-along and --rolls");
  g->add_option("--points-along", o.points_along, "points along the ring")->capture_default_str();
  g->add_option("--rolls", o.rolls, "roll variants about the approach axis [deg], e.g. 0,180")
      ->delimiter(',')
      ->capture_default_str();
  g->add_option("--first", o.first_deg, "angle of the first point from the gap's centre [deg]")->capture_default_str();
  g->add_option("--last", o.last_deg, "angle of the last point [deg]")->capture_default_str();
  g->callback([] { generateRing(o); });
}

}  // namespace regrip::app
