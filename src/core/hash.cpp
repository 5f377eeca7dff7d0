#include "regrip/core/hash.hpp"

#include <fstream>
#include <sstream>

namespace regrip {

Fnv1a& Fnv1a::addFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  add(file.filename().string());
  if (!in) return add(std::string_view("<missing>"));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  add(std::uint64_t(text.size()));
  return add(text);
}

}  // namespace regrip
