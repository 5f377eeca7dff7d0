#include "regrip/ompl_support/seed.hpp"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace regrip::ompl_support {

void seedOmpl(std::uint32_t seed) {
  // A second call restarts OMPL's seed generator, and OMPL reports an error that
  // the change "will not lead to deterministic sampling": that holds for
  // generators already made, and regrip keeps none across calls (every planner,
  // sampler and simplifier is made per call, arm_planning/arm_motion.hpp), so a
  // reseed repeats the draws that follow it (`regrip bench solve` reseeds per
  // run; docs/benchmarks.md). The message is silenced for that call only.
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

}  // namespace regrip::ompl_support
