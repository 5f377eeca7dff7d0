// regrip: intricate manipulation planning with grasp feasibility zones.
#include <iostream>

#include "app/commands.hpp"
#include "regrip/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"regrip: plan how two arms carry an object through narrow passages, handing it over on the way"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "regrip 0.1.0");
  regrip::app::addSceneCommands(app);
  regrip::app::addRoadmapCommands(app);
  regrip::app::addPlanCommands(app);
  regrip::app::addSolveCommands(app);
  regrip::app::addRobotCommands(app);
  regrip::app::addRobotSetupCommand(app);
  regrip::app::addRobotMeshCommands(app);
  regrip::app::addViewCommands(app);
  regrip::app::addBenchCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;  // usage errors are bad input too
  } catch (const regrip::InputError& e) {
    std::cerr << "regrip: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "regrip: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "regrip: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
