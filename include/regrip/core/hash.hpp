#pragma once
// The one content hash of regrip: 64-bit FNV-1a. Stores record it for what their
// contents were computed from (the scene's geometry, the zones' inputs), so a
// change of input is detected; it is not a cryptographic hash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace regrip {

class Fnv1a {
 public:
  /// FNV-1a's 64-bit offset basis (0xcbf29ce484222325).
  static constexpr std::uint64_t kOffsetBasis = 14695981039346656037ULL;
  /// The basis regrip's scene geometry hash has always started from: the offset
  /// basis with its last digit lost. Stores record that hash and refuse a scene
  /// whose hash differs, so Scene::geometryHash keeps this start; new hashes use
  /// kOffsetBasis.
  static constexpr std::uint64_t kSceneLegacyBasis = 1469598103934665603ULL;

  explicit Fnv1a(std::uint64_t basis = kOffsetBasis) : h_(basis) {}

  Fnv1a& add(const void* data, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ c[i]) * 1099511628211ULL;
    return *this;
  }
  Fnv1a& add(std::string_view s) { return add(s.data(), s.size()); }
  Fnv1a& add(double v) { return add(&v, sizeof v); }
  Fnv1a& add(std::uint64_t v) { return add(&v, sizeof v); }
  std::uint64_t value() const { return h_; }
  /// 16 lower-case hex digits.
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_;
};

}  // namespace regrip
