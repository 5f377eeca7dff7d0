#pragma once
// The one content hash of regrip: 64-bit FNV-1a (prime 1099511628211) from
// regrip's own offset basis, 1469598103934665603 -- one digit short of the
// standard 14695981039346656037. The first versions used it; stores record hashes
// made with it (the scene's geometry, the zones' inputs), so it stays: changing it
// would refuse every existing store as built for another scene. A content hash for
// detecting changed inputs, not a cryptographic one.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace regrip {

class Fnv1a {
 public:
  static constexpr std::uint64_t kOffsetBasis = 1469598103934665603ULL;
  static constexpr std::uint64_t kPrime = 1099511628211ULL;

  Fnv1a& add(const void* data, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ c[i]) * kPrime;
    return *this;
  }
  Fnv1a& add(std::string_view s) { return add(s.data(), s.size()); }
  Fnv1a& add(double v) { return add(&v, sizeof v); }
  Fnv1a& add(std::uint64_t v) { return add(&v, sizeof v); }
  /// A file as its name (not its directory), its length and its bytes, so that
  /// moving text from one file to the next changes the hash; a file that cannot be
  /// read adds its name and "<missing>".
  Fnv1a& addFile(const std::filesystem::path& file);
  std::uint64_t value() const { return h_; }
  /// 16 lower-case hex digits.
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_ = kOffsetBasis;
};

}  // namespace regrip
