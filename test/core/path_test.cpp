#include "regrip/core/path.hpp"

#include <gtest/gtest.h>

#include "regrip/core/hash.hpp"

namespace regrip {
namespace {

Configuration at(double x, double y, double z) { return {{x, y, z}, Eigen::Quaterniond::Identity()}; }

TEST(Path, LengthIsTheSumOfSegments) {
  const Metric m(0.05);
  // A 3-4-5 corner: 0.3 along x, then 0.4 along y.
  const std::vector<Configuration> p{at(0, 0, 0), at(0.3, 0, 0), at(0.3, 0.4, 0)};
  EXPECT_NEAR(pathLength(m, p), 0.7, 1e-12);
  EXPECT_EQ(pathLength(m, {p[0]}), 0.0);
}

TEST(Path, PointAlongWalksSegmentsAndClamps) {
  const Metric m(0.05);
  const std::vector<Configuration> p{at(0, 0, 0), at(0.3, 0, 0), at(0.3, 0.4, 0)};
  EXPECT_NEAR((pointAlong(m, p, 0.15).p - Eigen::Vector3d(0.15, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((pointAlong(m, p, 0.5).p - Eigen::Vector3d(0.3, 0.2, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((pointAlong(m, p, -1).p - p.front().p).norm(), 0, 1e-12);
  EXPECT_NEAR((pointAlong(m, p, 9).p - p.back().p).norm(), 0, 1e-12);
  EXPECT_THROW(pointAlong(m, {}, 0.0), std::logic_error);
}

TEST(Hash, Fnv1aKnownValues) {
  // FNV-1a from regrip's offset basis (core/hash.hpp): the empty string hashes to
  // the basis; the others computed by hand (Python: h = ((h ^ byte) * prime) mod 2^64).
  EXPECT_EQ(Fnv1a().value(), 1469598103934665603ULL);
  EXPECT_EQ(Fnv1a().add(std::string_view("a")).value(), 0x44bd8ad473cd9906ULL);
  EXPECT_EQ(Fnv1a().add(std::string_view("foobar")).hex(), "88fad7c0a8ff07f2");
  // Byte order matters: FNV is not a sum.
  EXPECT_NE(Fnv1a().add(std::string_view("ab")).value(), Fnv1a().add(std::string_view("ba")).value());
}

}  // namespace
}  // namespace regrip
