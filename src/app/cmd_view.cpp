// Placeholder until the viewer lands: regrip view.
#include "app/commands.hpp"

namespace regrip::app {
void addViewCommands(CLI::App&) {}
}  // namespace regrip::app
