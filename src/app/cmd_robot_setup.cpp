// regrip robot setup: the allowed-collision matrix computed as MoveIt's setup
// assistant computes it, written with the arms as an SRDF the user keeps and names
// in robot.yaml (`srdf:`; docs/robot.md, "robot setup").
#include <cstdio>
#include <cstdlib>
#include <map>

#include "app/commands.hpp"
#include "regrip/core/error.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/robot/allowed_collisions.hpp"

namespace regrip::app {

namespace {

struct RobotSetupOptions {
  std::string robot, urdf, groups, out;
  int samples = 10000;
  std::uint64_t seed = 1;
};

int robotSetup(const RobotSetupOptions& o) {
  if (o.robot.empty() == o.urdf.empty()) throw InputError("", "--robot", "give exactly one of --robot and --urdf");
  grasps::RobotFiles rf;
  if (!o.robot.empty()) {
    rf = grasps::readRobotFiles(o.robot, packagePathOption());
    if (!o.groups.empty()) rf.groups = o.groups;
  } else {
    rf.urdf = o.urdf;
    rf.groups = o.groups;
    rf.options.package_path = packagePathOption();
  }
  robot::AclParams params;
  params.never_samples = o.samples;
  params.seed = o.seed;
  params.validate();
  // The home is reported below, with the new list, instead of refused at load.
  rf.options.check_home = false;
  const auto model = robot::RobotModel::load(rf.urdf, rf.groups, rf.options);
  const robot::RobotSetup setup = robot::setupSrdf(*model, params);
  robot::writeSrdf(setup.srdf, o.out);
  std::map<std::string, int> by_reason;
  for (const auto& d : setup.srdf.disabled_collisions) ++by_reason[d.reason];
  std::printf("robot '%s': %zu arms, %zu disabled pairs (", model->name().c_str(), model->arms().size(),
              setup.srdf.disabled_collisions.size());
  const char* sep = "";
  for (const auto& [reason, n] : by_reason) {
    std::printf("%s%s %d", sep, reason.c_str(), n);
    sep = ", ";
  }
  std::printf("); %s\n", o.out.c_str());
  if (o.samples > 0)
    std::printf(
        "'Never': pairs not seen colliding in %d random configurations (seed %llu); review them, an unsampled "
        "configuration may still collide\n",
        o.samples, static_cast<unsigned long long>(o.seed));
  if (setup.home_collisions.empty()) return 0;
  std::fprintf(stderr, "regrip: %zu link pairs collide at the home configuration (loading will refuse them):\n",
               setup.home_collisions.size());
  for (const auto& [a, b] : setup.home_collisions)
    std::fprintf(stderr, "  %s / %s\n", model->links()[a].name.c_str(), model->links()[b].name.c_str());
  return 1;
}

}  // namespace

void addRobotSetupCommand(CLI::App& app) {
  static RobotSetupOptions o;
  auto* robot = app.add_subcommand("robot", "the robot description: SRDF setup");
  robot->require_subcommand(1);
  auto* s = robot->add_subcommand(
      "setup", "compute the allowed-collision matrix as MoveIt's setup assistant does and write an SRDF");
  s->add_option("--robot", o.robot, "a robot file (robot.yaml): its URDF, groups file and options");
  s->add_option("--urdf", o.urdf, "the URDF (instead of --robot)");
  addPackagePathOption(*s);
  s->add_option("--groups", o.groups, "the groups file (default with --robot: the robot file's)");
  s->add_option("--samples", o.samples, "random configurations of the 'Never' pass (0: none; else at least 1000)")
      ->capture_default_str();
  s->add_option("--seed", o.seed, "seed of the sampled configurations")->capture_default_str();
  s->add_option("-o,--out", o.out, "the SRDF to write")->required();
  s->callback([] {
    const int rc = robotSetup(o);
    if (rc != 0) std::exit(rc);
  });
}

}  // namespace regrip::app
