#pragma once
// OMPL planners by name, for any state space: the object's SE(3) (roadmap layer)
// or an arm's joint space (arm_planning). Nothing here knows about either; see
// docs/architecture.md ("Layers").
#include <memory>
#include <string>
#include <vector>

namespace ompl::base {
class Planner;
class SpaceInformation;
}  // namespace ompl::base

namespace regrip::ompl_support {

/// The planner names makePlanner accepts, in the order `regrip bench ompl` lists them.
const std::vector<std::string>& plannerNames();

/// A new planner `name` (one of plannerNames()) on `si`, with OMPL's default
/// parameters. The space information must be set up by the caller.
/// @throws std::invalid_argument for an unknown name (the message lists the known ones).
std::shared_ptr<ompl::base::Planner> makePlanner(const std::shared_ptr<ompl::base::SpaceInformation>& si,
                                                 const std::string& name);

}  // namespace regrip::ompl_support
