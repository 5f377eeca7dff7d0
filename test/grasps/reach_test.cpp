// The reach bound that refuses a grasp without IK (KinematicChain::reach,
// GraspChecker::withinReach): it must never refuse a reachable target, and it
// must be close enough to the true reach to be worth having.
#include <gtest/gtest.h>

#include "grasps/fixture.hpp"
#include "regrip/core/rng.hpp"

namespace regrip::grasps {
namespace {

TEST(Reach, BoundsTheToolOverRandomJointValuesAndIsNearlyReached) {
  const auto& b = test::Bundled::get();
  for (const auto& arm : b.robot.model->arms()) {
    const auto& chain = arm.chain;
    // The PR2 arm's joint origins (docs/robot.md): upper arm 0.1 + 0.4, forearm
    // 0.321, then the tool beyond the wrist; the bound is at least their sum.
    EXPECT_GT(chain.reach(), 0.821) << arm.name;
    Rng rng(7);
    double longest = 0;
    for (int i = 0; i < 20000; ++i) {
      const double d = (chain.forward(chain.random(rng)).p - chain.shoulder()).norm();
      ASSERT_LE(d, chain.reach() + 1e-12) << arm.name;
      longest = std::max(longest, d);
    }
    // A straight arm reaches within 1 % of the bound.
    EXPECT_GT(longest, 0.99 * chain.reach()) << arm.name;
  }
}

TEST(Reach, ATargetBeyondTheReachIsRefusedWithoutIk) {
  const auto& b = test::Bundled::get();
  const GraspChecker checker(b.robot.model, b.robot.X_WR, b.puzzle.scene.world(), b.robot.grasps);
  GraspWorkspace ws(checker);
  Rng rng(1);
  // The ring 3 m above the card: far beyond both arms (shoulders 0.25 m above it).
  Configuration far = b.puzzle.problems.get("change").start;
  far.p.z() += 3.0;
  const int arm = 0;
  const int grasp = b.robot.grasps.forArm(b.robot.model->arm(arm).name).front();
  EXPECT_FALSE(checker.withinReach(arm, checker.toolTarget(arm, grasp, far)));
  const auto f = checkAtPose(checker, ws, arm, grasp, far, rng);
  EXPECT_FALSE(f.feasible);
  EXPECT_EQ(f.reason, Stop::kOutOfReach);
  // At the start the ring is about 0.6 m from the shoulders and every grasp point
  // within 5 cm of the ring's centre, well inside the ~0.9 m reach: none is refused
  // by the bound, and every feasible one is within it.
  const Configuration start = b.puzzle.problems.get("change").start;
  for (int a = 0; a < int(b.robot.model->arms().size()); ++a)
    for (int g : b.robot.grasps.forArm(b.robot.model->arm(a).name)) {
      Rng r(2);
      const auto at = checkAtPose(checker, ws, a, g, start, r);
      EXPECT_TRUE(checker.withinReach(a, checker.toolTarget(a, g, start))) << "arm " << a << " grasp " << g;
      EXPECT_FALSE(!at.feasible && at.reason == Stop::kOutOfReach) << "arm " << a << " grasp " << g;
    }
}

}  // namespace
}  // namespace regrip::grasps
