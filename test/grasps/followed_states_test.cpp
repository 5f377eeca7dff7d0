// followPath's report of the states it accepted (plan extraction replays them):
// they start at the start point, advance along the path, and at each one the
// arm's tool holds the object where the path puts it.
#include <gtest/gtest.h>

#include "grasps/fixture.hpp"
#include "regrip/core/path.hpp"

namespace regrip::grasps {
namespace {

TEST(FollowedStates, EachStateHoldsTheObjectWhereThePathIs) {
  const auto& b = test::Bundled::get();
  const GraspChecker checker(b.robot.model, b.robot.X_WR, b.puzzle.scene.world(), b.robot.grasps);
  GraspWorkspace ws(checker);
  // The ring lifted 5 cm clear of the card, then moved 2 cm further up: free space.
  Configuration a = b.puzzle.problems.get("change").start;
  a.p.y() += 0.08;
  Configuration c = a;
  c.p.z() += 0.02;
  const std::vector<Configuration> path{a, c};
  const double s0 = 0.005;  // follow from 5 mm along the path
  const Configuration x0 = pointAlong(checker.metric(), path, s0);
  int arm = -1, grasp = -1;
  PoseFeasibility at;
  for (int g : b.robot.grasps.forArm("left")) {
    Rng rng(3);
    at = checkAtPose(checker, ws, 0, g, x0, rng);
    if (at.feasible) {
      arm = 0;
      grasp = g;
      break;
    }
  }
  ASSERT_GE(grasp, 0) << "no left grasp feasible in free space in front of the card";
  Rng rng(4);
  FollowedStates states;
  const auto f = followPath(checker, ws, arm, grasp, path, s0, at.q, rng, 1.0, {}, &states);
  ASSERT_EQ(f.stop, Stop::kEndOfPath);
  ASSERT_EQ(states.s.size(), states.q.size());
  ASSERT_EQ(int(states.s.size()), f.states + 1);  // the start, then every accepted state
  EXPECT_EQ(states.s.front(), s0);
  EXPECT_NEAR(states.s.back(), 0.02, 1e-12);
  const auto& chain = b.robot.model->arm(arm).chain;
  for (std::size_t i = 0; i < states.s.size(); ++i) {
    if (i > 0) {
      EXPECT_GT(states.s[i], states.s[i - 1]);
      EXPECT_LE(states.s[i] - states.s[i - 1], checker.resolution() + 1e-12);
    }
    // Independent of the follow: FK of the reported joints against the target of
    // the object at the reported path distance (IK tolerance 1e-5 m).
    const Configuration tool = chain.pose(states.q[i]);
    const Configuration want = checker.toolTarget(arm, grasp, pointAlong(checker.metric(), path, states.s[i]));
    EXPECT_LT((tool.p - want.p).norm(), 2e-5) << i;
  }
}

}  // namespace
}  // namespace regrip::grasps
