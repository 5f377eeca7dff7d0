// The certified motion rule (collision/certified_motion.hpp) on systems whose
// separations are known in closed form: points moving along lines past walls.
#include "regrip/collision/certified_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace regrip::collision {
namespace {

// A point moving on straight segments between given positions (1D along x, at
// height y above a wall lying on the x axis from wall_lo to wall_hi with the
// given half-thickness). Separation = exact distance from the point to the wall
// (a segment of the x axis, thickened). One pair.
class PointPastWall : public CertifiablePath {
 public:
  PointPastWall(std::vector<double> xs, double y, double wall_lo, double wall_hi, double half_thickness)
      : xs_(std::move(xs)), y_(y), lo_(wall_lo), hi_(wall_hi), t_(half_thickness) {}
  int pairCount() const override { return 1; }
  int segmentCount() const override { return int(xs_.size()) - 1; }
  bool checked(int, int) const override { return true; }
  bool continuesFrom(int, int) const override { return true; }
  double displacement(int k, int) const override { return std::abs(xs_[k + 1] - xs_[k]); }
  void setState(int k, double s) override {
    x_ = xs_[k] + s * (xs_[k + 1] - xs_[k]);
    ++states;
  }
  double separation(int, double) override {
    const double dx = x_ < lo_ ? lo_ - x_ : x_ > hi_ ? x_ - hi_ : 0.0;
    return std::hypot(dx, std::max(0.0, std::abs(y_) - t_)) - (dx == 0 && std::abs(y_) <= t_ ? 1.0 : 0.0);
  }
  std::string pairName(int) const override { return "point with wall"; }
  int states = 0;

 private:
  std::vector<double> xs_;
  double y_, lo_, hi_, t_, x_ = 0;
};

TEST(CertifiedMotion, AThinWallBetweenTwoFreeStatesIsFound) {
  // From x = -1 to x = +1 through a wall 0.1 mm thick at x = 0: both ends are 1 m
  // from it, but 1 + 1 is not more than the 2 m the point moves: split, and the
  // midpoint lies in the wall.
  PointPastWall path({-1.0, 1.0}, 0.0, -5e-5, 5e-5, 1.0);
  const Certification c = certifyPath(path);
  EXPECT_FALSE(c.free);
  EXPECT_EQ(c.segment, 0);
  EXPECT_NEAR(c.s, 0.5, 1e-12);
  EXPECT_LT(c.separation, CertifyParams{}.clearance);
}

TEST(CertifiedMotion, AWallBesideTheMotionIsCertifiedApart) {
  // The same motion 1 mm above a wall 0.2 mm thick: the point never comes closer
  // than 0.9 mm, so the motion is free, and certified with finitely many splits.
  PointPastWall path({-1.0, 1.0}, 1e-3, -0.5, 0.5, 1e-4);
  const Certification c = certifyPath(path);
  EXPECT_TRUE(c.free);
  EXPECT_GT(c.queries, 2u);  // needed splits near the wall
}

TEST(CertifiedMotion, EndSeparationsThatCoverTheDisplacementNeedNoSplit) {
  // d0 + d1 = 0.6 + 0.6 > D = 1.0: accepted from the two ends alone.
  PointPastWall path({-0.5, 0.5}, 0.0, 1.1, 2.0, 0.0);  // wall from x = 1.1: d0 = 1.6, d1 = 0.6
  PointPastWall tight({0.0, 1.0}, 0.0, -0.6, -0.5, 0.0);  // wall ends at -0.5: d0 = 0.5, d1 = 1.5
  const Certification a = certifyPath(path);
  EXPECT_TRUE(a.free);
  EXPECT_LE(a.queries, 2u);
  EXPECT_TRUE(certifyPath(tight).free);
}

TEST(CertifiedMotion, TheBoundIsTheSumOfBothEndsNotEitherAlone) {
  // Moving 1 m away from a wall 0.3 m behind the start: d0 = 0.3 alone does not
  // cover D = 1, d0 + d1 = 0.3 + 1.3 does: free from the two ends, no split.
  PointPastWall away({0.0, 1.0}, 0.0, -1e9, -0.3, 0.0);
  const Certification a = certifyPath(away);
  EXPECT_TRUE(a.free);
  EXPECT_EQ(a.queries, 2u);
  // Towards a wall 1.2 m ahead of the start, stopping 0.2 m short: d0 + d1 = 1.4 > 1.
  PointPastWall towards({0.0, 1.0}, 0.0, 1.2, 1e9, 0.0);
  EXPECT_TRUE(certifyPath(towards).free);
  // A motion that ends 1 cm inside a wall is refused at its end.
  PointPastWall into({0.0, 1.0}, 0.0, 0.99, 1.5, 1.0);
  const Certification c = certifyPath(into);
  EXPECT_FALSE(c.free);
  EXPECT_NEAR(c.s, 1.0, 1e-12);
}

TEST(CertifiedMotion, AFarPairCertifiesManySegmentsWithOneQuery) {
  // 100 segments of 1 mm each, 1 m from the wall: one measurement covers them all.
  std::vector<double> xs;
  for (int i = 0; i <= 100; ++i) xs.push_back(5.0 + 1e-3 * i);
  PointPastWall path(xs, 0.0, -1.0, 4.0, 0.0);
  const Certification c = certifyPath(path);
  EXPECT_TRUE(c.free);
  EXPECT_EQ(c.queries, 1u);
}

TEST(CertifiedMotion, ACollisionAtAPathStateIsReportedThere) {
  std::vector<double> xs{-3.0, -2.0, 0.0, 2.0};  // the state at x = 0 is inside the wall
  PointPastWall path(xs, 0.0, -0.1, 0.1, 1.0);
  const Certification c = certifyPath(path);
  EXPECT_FALSE(c.free);
  // Found on segment 1 (x from -2 to 0): at its end, or by a split before it.
  EXPECT_EQ(c.segment, 1);
}

TEST(CertifiedMotion, ParametersAreChecked) {
  PointPastWall path({0.0, 1.0}, 0.0, 5, 6, 0);
  CertifyParams p;
  p.clearance = 0;
  EXPECT_THROW((void)certifyPath(path, p), std::logic_error);
}

}  // namespace
}  // namespace regrip::collision
