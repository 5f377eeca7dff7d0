#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include "regrip/object_planning/lazy_planner.hpp"
#include "regrip/roadmap/ompl_adapter.hpp"

namespace regrip::object_planning {

std::vector<Configuration> shortcutPath(const collision::CollisionWorld& world,
                                        const std::vector<Configuration>& path) {
  if (path.size() < 3) return path;
  auto si = roadmap::makeSpaceInformation(world);
  ompl::geometric::PathGeometric pg(si);
  ompl::base::State* st = si->allocState();
  for (const auto& X : path) {
    roadmap::toState(X, st);
    pg.append(st);
  }
  si->freeState(st);
  ompl::geometric::PathSimplifier simplifier(si);
  simplifier.shortcutPath(pg, 0, 0, 0.33, 0.005);
  simplifier.reduceVertices(pg);
  std::vector<Configuration> out;
  for (const auto* s : pg.getStates()) out.push_back(roadmap::fromState(s));
  // Independent re-validation: the simplifier's own checks used the same world,
  // but the result is what we hand on, so it is checked once more, whole.
  for (std::size_t i = 0; i + 1 < out.size(); ++i)
    if (!world.isMotionValid(out[i], out[i + 1])) return path;
  return out;
}

}  // namespace regrip::object_planning
