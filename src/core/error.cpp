#include "regrip/core/error.hpp"

namespace regrip::detail {

void checkFailed(const char* cond, const char* file, int line, const std::string& msg) {
  throw std::logic_error(std::string(file) + ":" + std::to_string(line) + ": check failed: " + cond +
                         (msg.empty() ? "" : ": " + msg));
}

}  // namespace regrip::detail
