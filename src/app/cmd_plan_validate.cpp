// regrip plan validate: the independent check of a plan file (docs/formats.md,
// "Plan validation"). Exit 0 valid, 1 invalid (the first violation named), 2 bad input.
// regrip plan identity: what a plan for a problem, robot file and grasp set carries.
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/commands.hpp"
#include "regrip/core/error.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/manipulation/plan_identity.hpp"
#include "regrip/plan/validate.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app {

namespace {

struct PlanValidateOptions {
  std::string puzzle, robot, grasps, plan;
  bool json = false;
};

int planValidate(const PlanValidateOptions& o) {
  const plan::Plan pl = plan::readPlan(o.plan);
  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  plan::ValidationReport r;
  try {  // a plan that does not fit the puzzle, robot or grasp set is bad input: name the plan file
    plan::checkPuzzle(pl, {pz.scene.name, pz.scene.geometryHash(), ""});  // another scene: before its robot loads
    const grasps::PuzzleRobot pr = loadRobotOption(pz, o.robot, o.grasps);
    const scene::Problem* found = nullptr;
    try {
      found = &pz.problems.get(pl.problem);
    } catch (const InputError& e) {  // the plan's field, as `view --plan` names it
      throw InputError("", "problem", e.message() + " (in " + e.file() + ")");
    }
    const scene::Problem& problem = *found;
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

struct PlanIdentityOptions {
  std::string puzzle, robot, grasps, problem;
};

void planIdentity(const PlanIdentityOptions& o) {
  const scene::Puzzle pz = scene::loadPuzzle(puzzleDirOrDefault(o.puzzle));
  const scene::Problem& problem = pz.problems.get(o.problem);
  const grasps::PuzzleRobot pr = loadRobotOption(pz, o.robot, o.grasps);
  std::cout << plan::toJson(manipulation::planIdentity(pz, problem, pr)).dump(2) << "\n";
}

}  // namespace

void addPlanValidateCommand(CLI::App& plan_group) {
  static PlanValidateOptions o;
  auto* v = plan_group.add_subcommand(
      "validate", "check a plan independently of the planner: collisions, limits, speeds, who holds the object");
  addPuzzleOption(*v, o.puzzle);
  addRobotOption(*v, o.robot);
  addGraspsOption(*v, o.grasps);
  v->add_option("PLAN", o.plan, "plan file (JSON, format regrip-plan/2)")->required();
  v->add_flag("--json", o.json, "print one JSON object: valid, the first violation");
  v->callback([] {
    const int rc = planValidate(o);
    if (rc != 0) std::exit(rc);
  });

  static PlanIdentityOptions io;
  auto* id = plan_group.add_subcommand(
      "identity",
      "print what a plan for a problem carries of the robot file and grasp set (JSON; docs/formats.md, \"Plan\"): "
      "for programs that write plans for regrip");
  addPuzzleOption(*id, io.puzzle);
  addRobotOption(*id, io.robot);
  addGraspsOption(*id, io.grasps);
  id->add_option("--problem", io.problem, "problem name")->required();
  id->callback([] { planIdentity(io); });
}

}  // namespace regrip::app
