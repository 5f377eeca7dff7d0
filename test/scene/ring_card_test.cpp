// The bundled ring-and-card puzzle is a real puzzle (issue: foundation, item 6):
// hooked starts and goals, narrow gap passages, and a ridge that matters.
#include "regrip/scene/ring_card.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "regrip/core/interpolation.hpp"
#include "regrip/core/rng.hpp"

namespace regrip::scene {
namespace {

constexpr double kPi = std::numbers::pi;

class RingCard : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { puzzle_ = new Puzzle(loadPuzzle(bundledPuzzleDir())); }
  static void TearDownTestSuite() { delete puzzle_; }
  static const Puzzle& pz() { return *puzzle_; }

  /// First keyframe step of the chain that fails, or -1.
  static int firstInvalidStep(const collision::CollisionWorld& w, const KeyframeChain& c) {
    if (!w.isValid(c.frames.front())) return 0;
    for (std::size_t i = 0; i + 1 < c.frames.size(); ++i)
      if (!w.isMotionValid(c.frames[i], c.frames[i + 1])) return int(i + 1);
    return -1;
  }
  static const KeyframeChain& chain(const std::string& name) {
    static const std::vector<KeyframeChain> chains = ringCardChains(pz());
    for (const auto& c : chains)
      if (c.name == name) return c;
    throw std::runtime_error("no chain " + name);
  }

 private:
  static Puzzle* puzzle_;
};
Puzzle* RingCard::puzzle_ = nullptr;

TEST_F(RingCard, EveryStartAndGoalIsValid) {
  for (const auto& p : pz().problems.problems) {
    const auto w = pz().worldFor(p);
    EXPECT_TRUE(w.isValid(p.start)) << p.name << " start hits " << w.check(p.start).hit;
    EXPECT_TRUE(w.isValid(p.goal)) << p.name << " goal hits " << w.check(p.goal).hit;
    EXPECT_NO_THROW(validateProblem(pz(), p));
  }
}

// Hooked: the ring encircles card material, so every straight translation of
// 5 cm away from a start or goal collides, in any direction.
TEST_F(RingCard, StartsAndGoalsAreHookedAgainstTranslations) {
  Rng rng(7);
  for (const auto& p : pz().problems.problems) {
    const auto w = pz().worldFor(p);
    for (const Configuration& X : {p.start, p.goal}) {
      int free = 0;
      for (int i = 0; i < 400; ++i) {
        const Eigen::Vector3d d = rng.unitVector();
        free += w.isMotionValid(X, {X.p + 0.05 * d, X.q});
      }
      EXPECT_EQ(free, 0) << p.name;
    }
  }
}

// Turning on the way does not free it: a straight motion that moves the ring's
// centre 5 cm while turning it up to 0.5 rad about any axis collides. (Hooked is
// caged, not frozen: the ring can spin about its own axis, slide along its own
// circle through the hole and turn about the line through its two crossings of
// the card; with turns up to 1 rad, about 1 motion in 2000 threads it that way.)
TEST_F(RingCard, StartsAndGoalsAreHookedAgainstScrewMotions) {
  Rng rng(11);
  for (const auto& p : pz().problems.problems) {
    const auto w = pz().worldFor(p);
    for (const Configuration& X : {p.start, p.goal}) {
      int free = 0;
      for (int i = 0; i < 400; ++i) {
        const Eigen::Quaterniond turn(Eigen::AngleAxisd(rng.uniform(0.0, 0.5), rng.unitVector()));
        free += w.isMotionValid(X, {X.p + 0.05 * rng.unitVector(), turn * X.q});
      }
      EXPECT_EQ(free, 0) << p.name;
    }
  }
}

TEST_F(RingCard, EveryProblemHasAValidSolutionChain) {
  for (const char* name : {"change", "change_slide", "flip", "dhook", "change_obstacle"}) {
    const KeyframeChain& c = chain(name);
    const std::string problem = std::string(name) == "change_slide" ? "change" : name;
    const Problem& p = pz().problems.get(problem);
    EXPECT_EQ(firstInvalidStep(pz().worldFor(p), c), -1) << name;
    EXPECT_LT(pz().scene.world().metric()(c.frames.front(), p.start), 1e-12) << name;
    EXPECT_LT(pz().scene.world().metric()(c.frames.back(), p.goal), 1e-12) << name;
  }
  EXPECT_EQ(firstInvalidStep(pz().scene.world(), chain("join_regions")), -1);
}

TEST_F(RingCard, TheObstacleBlocksTheRoutesOverTheCard) {
  const auto w = pz().worldFor(pz().problems.get("change_obstacle"));
  EXPECT_GE(firstInvalidStep(w, chain("change")), 1);
  EXPECT_GE(firstInvalidStep(w, chain("change_slide")), 1);
}

// The ring leaves a hole only through its gap, and the gap is tight: shifting the
// slide sideways by 1 mm still passes, by 2.1 mm it collides; a gap turned 8
// degrees away from the card collides too.
TEST_F(RingCard, GapSlideHasAtMostTwoMillimetresClearanceASide) {
  const auto w = pz().scene.world();
  const KeyframeChain& c = chain("change_slide");
  const Configuration gapDown = c.frames[1];  // after the spin
  const Configuration across = c.frames[2];   // slid to hole B
  ASSERT_TRUE(w.isMotionValid(gapDown, across));
  for (double side : {-1.0, 1.0}) {
    const Eigen::Vector3d ok(0, side * 0.0010, 0), bad(0, side * 0.0021, 0);
    EXPECT_TRUE(w.isMotionValid({gapDown.p + ok, gapDown.q}, {across.p + ok, across.q})) << side;
    EXPECT_FALSE(w.isMotionValid({gapDown.p + bad, gapDown.q}, {across.p + bad, across.q})) << side;
    const Eigen::Quaterniond turned(Eigen::AngleAxisd(side * 8.0 * kPi / 180.0, Eigen::Vector3d::UnitX()));
    EXPECT_FALSE(w.isMotionValid({gapDown.p, turned * gapDown.q}, {across.p, turned * across.q})) << side;
  }
  // Without the quarter spin the gap is elsewhere and the same slide collides.
  EXPECT_FALSE(w.isMotionValid(c.frames[0], {across.p, c.frames[0].q}));
}

// The ridge stops the ring from being turned over just above the card (paper
// Fig. 5): lifted only as far as the card's top edge needs, the half turn about
// the vertical collides with the ridge, and is free once the ridge is removed.
TEST_F(RingCard, RidgeBlocksFlippingInPlace) {
  const RingCardLayout L = RingCardLayout::fromPuzzle(pz());
  const Problem& p = pz().problems.get("flip");
  ChainBuilder b("flip_in_place", p.start);
  b.spin(Eigen::Vector3d::UnitZ(), -kPi / 2)
      .moveTo({L.hole_a.x(), 0, L.card_top + L.ring_radius + L.tube_radius + 0.003})
      .rotate(Eigen::Vector3d::UnitZ(), kPi);
  const KeyframeChain inPlace = b.build();
  const auto withRidge = pz().scene.world();
  EXPECT_EQ(firstInvalidStep(withRidge, inPlace), 3);          // the lift is fine, the turn is not
  EXPECT_EQ(withRidge.check(inPlace.frames[3]).hit, "ridge");  // a quarter turn: across the ridge

  Scene noRidge = pz().scene;
  std::erase_if(noRidge.fixed, [](const SceneObject& o) { return o.name == "ridge"; });
  EXPECT_EQ(firstInvalidStep(noRidge.world(), inPlace), -1);
}

}  // namespace
}  // namespace regrip::scene
