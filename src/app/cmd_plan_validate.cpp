// regrip plan validate: the independent check of a plan file (docs/formats.md,
// "Plan validation"). Exit 0 valid, 1 invalid (the first violation named), 2 bad input.
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/commands.hpp"
#include "regrip/core/error.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/manipulation/plan_check.hpp"
#include "regrip/plan/validate.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app {

namespace {

struct PlanValidateOptions {
  std::string puzzle, robot, plan;
  bool json = false;
};

int planValidate(const PlanValidateOptions& o) {
  const plan::Plan pl = plan::readPlan(o.plan);
  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  const plan::PuzzleIdentity puzzle{pz.scene.name, pz.scene.geometryHash()};
  plan::ValidationReport r;
  try {  // a plan that does not fit the puzzle is bad input: name the plan file
    plan::checkPuzzle(pl, puzzle);
    const grasps::PuzzleRobot pr = loadRobotOption(pz, o.robot);
    const scene::Problem& problem = pz.problems.get(pl.problem);
    const collision::CollisionWorld world = pz.worldFor(problem);
    r = plan::validatePlan(pl, manipulation::validationInputs(pz, problem, pr, world));
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    throw InputError(o.plan, e.field(), e.message());
  }
  if (o.json) {
    nlohmann::json j{
        {"valid", r.valid}, {"states_checked", r.states_checked}, {"distance_queries", r.distance_queries}};
    if (!r.valid)
      j["violation"] = {{"kind", plan::toString(r.kind)},
                        {"point", r.point},
                        {"time_from_start", r.time_from_start},
                        {"what", r.what},
                        {"bodies", r.bodies}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%s: %s\n", o.plan.c_str(), r.str().c_str());
  }
  return r.valid ? 0 : 1;
}

}  // namespace

void addPlanValidateCommand(CLI::App& plan_group) {
  static PlanValidateOptions o;
  auto* v = plan_group.add_subcommand(
      "validate", "check a plan independently of the planner: collisions, limits, speeds, who holds the object");
  addPuzzleOption(*v, o.puzzle);
  addRobotOption(*v, o.robot);
  v->add_option("PLAN", o.plan, "plan file (JSON, format regrip-plan/1)")->required();
  v->add_flag("--json", o.json, "print one JSON object: valid, the first violation");
  v->callback([] {
    const int rc = planValidate(o);
    if (rc != 0) std::exit(rc);
  });
}

}  // namespace regrip::app
