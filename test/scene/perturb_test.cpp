// Perturbed configurations within their cage (scene/perturb.hpp): the bounds of
// the draw (offset ball, turn about the body axis, tilt), the cage test (valid
// state, valid straight motion from the original), determinism, rejections, and
// the ring still hooked in its hole by a hand-made geometric test.
#include "regrip/scene/perturb.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "regrip/core/error.hpp"
#include "regrip/geometry/shapes.hpp"

namespace regrip::scene {
namespace {

using geometry::Shape;

Configuration at(double x, double y = 0, double z = 0) { return {{x, y, z}, Eigen::Quaterniond::Identity()}; }

/// A 1 cm cube beside a 2 mm wall at x in [-0.001, 0.001] that spans 1 m x 1 m.
collision::CollisionWorld wallWorld() {
  collision::CollisionWorld w(Metric(0.01), 0.0005);
  w.addFixed("wall", Shape::box({0.002, 1.0, 1.0}), Configuration::identity());
  w.setMovable("cube", Shape::box({0.01, 0.01, 0.01}));
  return w;
}

/// Nothing to hit: only the bounds of the draw matter.
collision::CollisionWorld emptyWorld() {
  collision::CollisionWorld w(Metric(0.01), 0.0005);
  w.setMovable("cube", Shape::box({0.01, 0.01, 0.01}));
  return w;
}

/// The angle between two unit vectors, robust near 0.
double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

TEST(Perturb, DrawsStayWithinTheOffsetBallAndTurnAboutTheBodyAxis) {
  const auto w = emptyWorld();
  // An arbitrary orientation, so a world-frame turn would show up as a wrong axis.
  const Configuration X{{0.1, -0.2, 0.3},
                        Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()))};
  PerturbParams p;
  p.offset_m = 0.004;
  p.turn_rad = 0.5;
  p.body_axis = {0, 0, 1};
  Rng rng(7);
  const auto r = perturbWithinCage(w, X, 200, p, rng);
  ASSERT_EQ(r.status, PerturbStatus::kComplete);
  ASSERT_EQ(r.configurations.size(), 200u);
  EXPECT_EQ(r.rejected(), 0);  // nothing to collide with
  double max_offset = 0, max_turn = 0;
  for (const auto& Y : r.configurations) {
    const double d = (Y.p - X.p).norm();
    EXPECT_LE(d, *p.offset_m + 1e-15);
    max_offset = std::max(max_offset, d);
    // The relative rotation in the body frame, R^-1 R', is a rotation about z.
    const Eigen::AngleAxisd rel(X.q.inverse() * Y.q);
    EXPECT_LE(rel.angle(), p.turn_rad + 1e-12);
    if (rel.angle() > 1e-6) {
      EXPECT_LT(angleBetween(rel.axis().cwiseAbs(), Eigen::Vector3d::UnitZ()), 1e-9);
    }
    max_turn = std::max(max_turn, rel.angle());
  }
  // 200 draws fill their ranges: P(every offset < 0.9 r) = 0.729^200, P(every |turn| < 0.9 t) = 0.9^200.
  EXPECT_GT(max_offset, 0.9 * *p.offset_m);
  EXPECT_GT(max_turn, 0.9 * p.turn_rad);
}

TEST(Perturb, OffsetsAreUniformInTheBallNotOnItsRadius) {
  // Uniform in a ball of radius r: a fraction (1/2)^3 = 1/8 lies within r/2. A
  // radius uniform in [0, r] would put half there.
  const auto w = emptyWorld();
  PerturbParams p;
  p.turn_rad = 0;
  Rng rng(3);
  const auto r = perturbWithinCage(w, at(0), 2000, p, rng);
  int inner = 0;
  for (const auto& Y : r.configurations) inner += Y.p.norm() < 0.5 * *p.resolved(w.metric().L()).offset_m;
  EXPECT_NEAR(inner, 250, 60);  // sd = sqrt(2000 * 1/8 * 7/8) = 15
}

TEST(Perturb, TiltMovesTheBodyAxisByAtMostTiltRad) {
  const auto w = emptyWorld();
  const Configuration X{{0, 0, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitY()))};
  PerturbParams p;
  p.turn_rad = 0.3;
  p.tilt_rad = 0.1;
  p.body_axis = {1, 0, 0};  // any axis: not only the ring's
  Rng rng(11);
  const auto r = perturbWithinCage(w, X, 300, p, rng);
  double max_tilt = 0;
  for (const auto& Y : r.configurations) {
    // The body axis in the world before and after: apart by the tilt alone (the
    // turn is about the axis itself).
    const double tilt = angleBetween(X.q * Eigen::Vector3d::UnitX(), Y.q * Eigen::Vector3d::UnitX());
    EXPECT_LE(tilt, p.tilt_rad + 1e-12);
    max_tilt = std::max(max_tilt, tilt);
    EXPECT_LE(rotationAngle(X.q.inverse() * Y.q), p.turn_rad + p.tilt_rad + 1e-12);
  }
  EXPECT_GT(max_tilt, 0.9 * p.tilt_rad);
}

TEST(Perturb, ADrawBeyondTheWallIsFreeButRejectedAsAnotherCage) {
  // The cube's face is 4 mm from the wall; offsets up to 3 cm put many draws in
  // the wall (invalid) and many on its far side: free, but no straight motion
  // from the original reaches them, so they are not in its cage.
  const auto w = wallWorld();
  const Configuration X = at(-0.01);
  PerturbParams p;
  p.offset_m = 0.03;
  p.turn_rad = 0;
  Rng rng(5);
  const auto r = perturbWithinCage(w, X, 50, p, rng);
  ASSERT_EQ(r.status, PerturbStatus::kComplete);
  EXPECT_GT(r.rejected_invalid, 0);
  EXPECT_GT(r.rejected_motion, 0);
  EXPECT_EQ(r.draws, 50 + r.rejected());
  for (const auto& Y : r.configurations) {
    EXPECT_TRUE(w.isValid(Y));
    EXPECT_LE(Y.p.x(), -0.006 + 1e-12);  // the cube's face x + 0.005 stays left of the wall at -0.001
    EXPECT_TRUE(w.isMotionValid(X, Y));
  }
}

TEST(Perturb, NoRoomAtAllEndsAtTheDrawLimitWithEveryDrawCounted) {
  // Workspace bounds a nanometre around the original's origin: a draw stays inside
  // with probability (1e-9 / 0.005)^3 at most, so every draw leaves them.
  auto w = emptyWorld();
  w.setWorkspace(Eigen::Vector3d::Constant(-1e-9), Eigen::Vector3d::Constant(1e-9));
  PerturbParams p;
  p.max_draws_per_accept = 7;
  Rng rng(1);
  const auto r = perturbWithinCage(w, at(0), 3, p, rng);
  EXPECT_EQ(r.status, PerturbStatus::kDrawLimit);
  EXPECT_TRUE(r.configurations.empty());
  EXPECT_EQ(r.draws, 21);
  EXPECT_EQ(r.rejected_invalid, 21);
  EXPECT_EQ(r.rejected_motion, 0);
}

TEST(Perturb, SameSeedSameDrawsOtherSeedOthers) {
  const auto w = emptyWorld();
  PerturbParams p;
  p.tilt_rad = 0.05;
  Rng a(42), b(42), c(43);
  const auto ra = perturbWithinCage(w, at(0), 20, p, a);
  const auto rb = perturbWithinCage(w, at(0), 20, p, b);
  const auto rc = perturbWithinCage(w, at(0), 20, p, c);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(ra.configurations[i].p, rb.configurations[i].p);
    EXPECT_EQ(ra.configurations[i].q.coeffs(), rb.configurations[i].q.coeffs());
  }
  EXPECT_NE(ra.configurations[0].p, rc.configurations[0].p);
}

TEST(Perturb, BadParametersNameTheirField) {
  auto field = [](auto mutate) {
    PerturbParams p;
    mutate(p);
    try {
      p.validate();
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(field([](PerturbParams& p) { p.offset_m = std::nan(""); }), "offset_m");
  EXPECT_EQ(field([](PerturbParams& p) { p.offset_m = -0.001; }), "offset_m");
  EXPECT_EQ(field([](PerturbParams& p) { p.turn_rad = -0.1; }), "turn_rad");
  EXPECT_EQ(field([](PerturbParams& p) { p.turn_rad = 4.0; }), "turn_rad");
  EXPECT_EQ(field([](PerturbParams& p) { p.tilt_rad = std::nan(""); }), "tilt_rad");
  EXPECT_EQ(field([](PerturbParams& p) { p.tilt_rad = 2.0; }), "tilt_rad");
  EXPECT_EQ(field([](PerturbParams& p) { p.body_axis = Eigen::Vector3d::Zero(); }), "body_axis");
  EXPECT_EQ(field([](PerturbParams& p) { p.max_draws_per_accept = 0; }), "max_draws_per_accept");
  EXPECT_EQ(field([](PerturbParams&) {}), "(accepted)");
  PerturbParams bad;
  bad.offset_m = -1;
  Rng rng(1);
  EXPECT_THROW((void)perturbWithinCage(emptyWorld(), at(0), 1, bad, rng), InputError);
}

// --- The ring and the card -------------------------------------------------

class RingCardPerturb : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { puzzle_ = new Puzzle(loadPuzzle(bundledPuzzleDir())); }
  static void TearDownTestSuite() { delete puzzle_; }
  static const Puzzle& pz() { return *puzzle_; }

  /// Where the ring's centre circle (radius 0.05 about its local z, in its local
  /// x-y plane) crosses the card's plane y = 0: the (x, z) of each crossing.
  static std::vector<Eigen::Vector2d> crossings(const Configuration& X) {
    constexpr int kN = 7200;
    std::vector<Eigen::Vector2d> out;
    auto point = [&](int i) {
      const double phi = 2.0 * std::numbers::pi * i / kN;
      return Eigen::Vector3d(X * Eigen::Vector3d(0.05 * std::cos(phi), 0.05 * std::sin(phi), 0));
    };
    for (int i = 0; i < kN; ++i) {
      const Eigen::Vector3d a = point(i), b = point(i + 1);
      if ((a.y() <= 0) != (b.y() <= 0)) {
        const Eigen::Vector3d c = a + (b - a) * (a.y() / (a.y() - b.y()));
        out.push_back({c.x(), c.z()});
      }
    }
    return out;
  }
  /// Hooked in the hole at (x, z) = hole (radius 12 mm, scene.yaml) as the ring's
  /// start is in `change`: the centre circle crosses the card's plane twice, once
  /// inside the hole and once above the card's top edge (z = 0.07), so the ring
  /// encircles the bridge of card between the hole and the edge (docs/puzzle.md).
  static bool hookedIn(const Configuration& X, const Eigen::Vector2d& hole) {
    const auto c = crossings(X);
    if (c.size() != 2) return false;
    const auto& lo = c[0].y() < c[1].y() ? c[0] : c[1];
    const auto& hi = c[0].y() < c[1].y() ? c[1] : c[0];
    return (lo - hole).norm() < 0.012 && hi.y() > 0.07;
  }

 private:
  static Puzzle* puzzle_;
};
Puzzle* RingCardPerturb::puzzle_ = nullptr;

TEST_F(RingCardPerturb, PerturbedStartsOfChangeAreValidAndStillHookedInHoleA) {
  const Problem& change = pz().problems.get("change");
  const Eigen::Vector2d holeA(-0.05, 0.045);
  ASSERT_TRUE(hookedIn(change.start, holeA));  // the test's own geometry, on the unperturbed start
  const auto w = pz().worldFor(change);
  const PerturbParams p;  // defaults: 5 mm, +-0.35 rad about the ring's axis (local z)
  Rng rng(1);
  const auto r = perturbWithinCage(w, change.start, 30, p, rng);
  ASSERT_EQ(r.status, PerturbStatus::kComplete);
  for (const auto& Y : r.configurations) {
    EXPECT_TRUE(w.isValid(Y));
    EXPECT_TRUE(w.isMotionValid(change.start, Y));
    EXPECT_LE((Y.p - change.start.p).norm(), 0.005 + 1e-15);
    EXPECT_TRUE(hookedIn(Y, holeA)) << Y.str();
  }
}

TEST_F(RingCardPerturb, AnOffsetFarLargerThanThePlayIsMostlyRejected) {
  // The tube has 8 mm of play in the hole and the card is 3 mm thick: offsets up
  // to 5 cm mostly put the ring into the card or the ridge.
  const Problem& change = pz().problems.get("change");
  const auto w = pz().worldFor(change);
  PerturbParams p;
  p.offset_m = 0.05;
  Rng rng(2);
  const auto r = perturbWithinCage(w, change.start, 5, p, rng);
  EXPECT_GT(r.rejected(), 0);
  EXPECT_GT(r.rejected_invalid, 0);
  for (const auto& Y : r.configurations) EXPECT_TRUE(hookedIn(Y, {-0.05, 0.045})) << Y.str();
}

TEST_F(RingCardPerturb, PerturbedProblemsKeepObstaclesAndRepeatForASeed) {
  const Problem& problem = pz().problems.get("change_obstacle");
  ASSERT_FALSE(problem.obstacles.empty());
  const auto a = perturbProblem(pz(), problem, 4, PerturbParams{}, 9);
  const auto b = perturbProblem(pz(), problem, 4, PerturbParams{}, 9);
  ASSERT_EQ(a.status, PerturbStatus::kComplete);
  ASSERT_EQ(a.problems.size(), 4u);
  EXPECT_EQ(a.start.draws, 4 + a.start.rejected());
  const auto w = pz().worldFor(problem);  // with the block
  for (int i = 0; i < 4; ++i) {
    const Problem& q = a.problems[i];
    EXPECT_EQ(q.name, "change_obstacle#" + std::to_string(i));
    EXPECT_EQ(q.obstacles.size(), problem.obstacles.size());
    EXPECT_TRUE(w.isMotionValid(problem.start, q.start));
    EXPECT_TRUE(w.isMotionValid(problem.goal, q.goal));
    EXPECT_TRUE(hookedIn(q.start, {-0.05, 0.045}));
    EXPECT_TRUE(hookedIn(q.goal, {0.05, 0.045}));
    EXPECT_EQ(q.start.p, b.problems[i].start.p);
    EXPECT_EQ(q.goal.q.coeffs(), b.problems[i].goal.q.coeffs());
    EXPECT_NE(q.start.p, problem.start.p);
  }
}

}  // namespace
}  // namespace regrip::scene
