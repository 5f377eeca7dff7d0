#include "regrip/core/metric.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "regrip/core/interpolation.hpp"
#include "regrip/core/rng.hpp"

namespace regrip {
namespace {

Configuration randomConfig(Rng& rng) {
  return rng.configuration(Eigen::Vector3d::Constant(-0.2), Eigen::Vector3d::Constant(0.2));
}

TEST(Metric, AxiomsOnRandomSamples) {
  const Metric d(0.05);
  Rng rng(42);
  for (int i = 0; i < 2000; ++i) {
    const auto a = randomConfig(rng), b = randomConfig(rng), c = randomConfig(rng);
    EXPECT_NEAR(d(a, a), 0.0, 1e-12);
    EXPECT_GT(d(a, b), 0.0);
    EXPECT_NEAR(d(a, b), d(b, a), 1e-12);
    EXPECT_LE(d(a, c), d(a, b) + d(b, c) + 1e-12);
  }
}

TEST(Metric, QuaternionSignDoesNotMatter) {
  const Metric d(0.05);
  Rng rng(3);
  const auto a = randomConfig(rng);
  Configuration b = a;
  b.q.coeffs() *= -1.0;  // the same rotation
  EXPECT_NEAR(d(a, b), 0.0, 1e-9);
}

TEST(Metric, KnownValues) {
  const Metric d(0.05);
  const Configuration a;
  const Configuration b({0.03, 0.04, 0.0},
                        Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ())));
  EXPECT_NEAR(d(a, b), 0.05 + 0.05 * std::numbers::pi / 2, 1e-12);
  const Configuration half({0, 0, 0},
                           Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX())));
  EXPECT_NEAR(d(a, half), 0.05 * std::numbers::pi, 1e-9);  // angle near pi stays exact
}

TEST(Metric, RejectsNonPositiveLength) {
  EXPECT_THROW(Metric(0.0), std::logic_error);
  EXPECT_THROW(Metric(std::nan("")), std::logic_error);
}

TEST(Interpolation, EndpointsAndConstantSpeed) {
  const Metric d(0.05);
  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    const auto a = randomConfig(rng), b = randomConfig(rng);
    EXPECT_NEAR(d(interpolate(a, b, 0.0), a), 0.0, 1e-9);
    EXPECT_NEAR(d(interpolate(a, b, 1.0), b), 0.0, 1e-9);
    const double total = d(a, b);
    // Constant speed: the distance covered grows linearly in t, in both terms.
    for (double t : {0.1, 0.25, 0.5, 0.8}) {
      const auto x = interpolate(a, b, t);
      EXPECT_NEAR(d(a, x), t * total, 1e-9 + 1e-7 * total);
      EXPECT_NEAR(d(x, b), (1 - t) * total, 1e-9 + 1e-7 * total);
    }
  }
}

TEST(Interpolation, DiscretizeRespectsResolution) {
  const Metric d(0.05);
  Rng rng(9);
  for (int i = 0; i < 100; ++i) {
    const auto a = randomConfig(rng), b = randomConfig(rng);
    const auto states = discretize(d, a, b, 0.001);
    ASSERT_GE(states.size(), 2u);
    EXPECT_EQ(d(states.front(), a), 0.0);
    EXPECT_EQ(d(states.back(), b), 0.0);
    for (std::size_t k = 1; k < states.size(); ++k) EXPECT_LE(d(states[k - 1], states[k]), 0.001 + 1e-9);
  }
}

TEST(Rng, SameSeedSameSequence) {
  Rng a(123), b(123), c(124);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform01();
    EXPECT_EQ(x, b.uniform01());
    differs |= x != c.uniform01();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, QuaternionsAreUnitAndSpread) {
  Rng rng(1);
  Eigen::Vector4d mean = Eigen::Vector4d::Zero();
  for (int i = 0; i < 20000; ++i) {
    const auto q = rng.unitQuaternion();
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    mean += q.coeffs().cwiseAbs();
  }
  mean /= 20000;
  // For uniform rotations each |component| has mean 8/(3 pi) ~ 0.4244 ... well, for
  // Haar-uniform unit quaternions E|q_i| = 1/2 * Gamma-ratio = 0.4244.
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(mean[k], 0.4244, 0.01);
}

TEST(Configuration, ComposeAndInvert) {
  Rng rng(8);
  const Metric d(1.0);
  for (int i = 0; i < 100; ++i) {
    const auto a = randomConfig(rng), b = randomConfig(rng);
    EXPECT_NEAR(d(a * a.inverse(), Configuration::identity()), 0.0, 1e-9);
    const Eigen::Vector3d p(0.1, -0.2, 0.3);
    EXPECT_NEAR(((a * b) * p - a * (b * p)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(d(Configuration::fromIsometry(a.isometry()), a), 0.0, 1e-9);
  }
  Configuration bad;
  bad.p.x() = std::nan("");
  EXPECT_FALSE(bad.isValid());
}

}  // namespace
}  // namespace regrip
