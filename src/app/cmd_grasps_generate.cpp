// regrip grasps generate-ring: a grasp set of the puzzle's ring from its parameters
// (grasps/ring_grasps.hpp), written in the grasp-set format so that every command
// can use it with --grasps FILE.
#include <algorithm>
#include <cstdio>

#include "app/commands.hpp"
#include "regrip/core/error.hpp"
#include "regrip/grasps/ring_grasps.hpp"
#include "regrip/grasps/setup.hpp"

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
  const grasps::PuzzleRobot robot = grasps::loadPuzzleRobot(pz);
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

}  // namespace

void addGraspsGenerateCommand(CLI::App& grasps) {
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
