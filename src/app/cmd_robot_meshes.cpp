// regrip robot export-meshes: a robot's mesh twin (robot/mesh_export.hpp, docs/robot.md
// "Mesh collision").
#include <cstdio>

#include "app/commands.hpp"
#include "regrip/robot/mesh_export.hpp"

namespace regrip::app {

void addRobotMeshCommands(CLI::App& app) {
  // `robot` may already hold other commands (another file's): add to it, or make it.
  CLI::App* robot = nullptr;
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == "robot") robot = sub;
  if (!robot) {
    robot = app.add_subcommand("robot", "robot descriptions (docs/robot.md)");
    robot->require_subcommand(1);
  }
  struct Options {
    std::string urdf, groups, out, package;
    robot::MeshTwinParams params;
    std::string fit = "circumscribed";
  };
  static Options o;
  auto* ex = robot->add_subcommand("export-meshes",
                                   "write a robot's collision primitives as STL meshes and a URDF that names them "
                                   "(a mesh twin, laid out as a ROS package: urdf/, meshes/, config/)");
  ex->add_option("--urdf", o.urdf, "the robot's URDF")->required()->check(CLI::ExistingFile);
  ex->add_option("--groups", o.groups, "groups file copied to config/groups.yaml")->check(CLI::ExistingFile);
  ex->add_option("-o,--out", o.out, "output directory")->required();
  ex->add_option("--package", o.package,
                 "name meshes package://NAME/meshes/<link>.stl (default: relative, ../meshes/<link>.stl)");
  ex->add_option("--chord-tolerance", o.params.tessellation.chord_tolerance,
                 "largest chord-to-arc distance on curved surfaces [m]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  ex->add_option("--max-edge", o.params.tessellation.max_edge, "longest edge on flat faces [m]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  ex->add_option("--fit", o.fit,
                 "circumscribed: the meshes contain the primitives; inscribed: their vertices lie on them")
      ->capture_default_str()
      ->check(CLI::IsMember({"circumscribed", "inscribed"}));
  ex->callback([] {
    o.params.groups = o.groups;
    o.params.package = o.package;
    o.params.tessellation.fit = o.fit == "inscribed" ? geometry::Fit::kInscribed : geometry::Fit::kCircumscribed;
    const auto r = robot::writeMeshTwin(o.urdf, o.out, o.params);
    for (const auto& m : r.meshes)
      std::printf("  %-28s %7zu triangles  %s\n", m.link.c_str(), m.triangles, m.file.c_str());
    std::printf("wrote %s: %zu meshes, %zu triangles\n", r.urdf.c_str(), r.meshes.size(), r.triangles);
  });
}

}  // namespace regrip::app
