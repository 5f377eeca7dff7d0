#include "regrip/ompl_support/seed.hpp"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace regrip::ompl_support {

void seedOmpl(std::uint32_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(seed);
}

}  // namespace regrip::ompl_support
