// Placeholder until the robot layer lands: grasps check, zones build | info, bench ik.
#include "app/commands.hpp"

namespace regrip::app {
void addRobotCommands(CLI::App&) {}
void addRobotBenchCommands(CLI::App&) {}
}  // namespace regrip::app
