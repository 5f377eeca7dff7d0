// verifySequence against the scripted model: the holds are written by hand from
// the script's feasibility intervals, so what verifies and what does not follows
// from the intervals alone.
#include "regrip/manipulation/verify_sequence.hpp"

#include <gtest/gtest.h>

#include "manipulation/scripted_model.hpp"
#include "regrip/core/error.hpp"

namespace regrip::manipulation {
namespace {

using mock::ScriptedModel;

// Arm 0 grasp 0 can carry the object over [0, 0.6], arm 1 grasp 0 over [0.5, 1]:
// a hand-off anywhere in [0.5, 0.6] completes the path. Arm 1 grasp 1 only
// exists on [0.7, 1].
ScriptedModel twoArms() {
  ScriptedModel m;
  m.grasps[{0, 0}] = {0, 0.6, 0.9};
  m.grasps[{1, 0}] = {0.5, 1.0, 0.8};
  m.grasps[{1, 1}] = {0.7, 1.0, 0.7};
  return m;
}

Hold hold(int arm, int grasp, double from, double to) {
  Hold h;
  h.arm = arm;
  h.grasp = grasp;
  h.from = from;
  h.to = to;
  return h;
}

TEST(VerifySequence, ASequenceThatHoldsVerifiesWithOneCheckAndOneFollowPerHold) {
  ScriptedModel m = twoArms();
  const auto v = verifySequence(m, {hold(0, 0, 0, 0.6), hold(1, 0, 0.6, 1.0)});
  EXPECT_TRUE(v.holds_up()) << v.why;
  EXPECT_EQ(v.failed_hold, -1);
  EXPECT_EQ(v.grasp_checks, 2);
  EXPECT_EQ(v.follows, 2);
  ASSERT_EQ(v.holds.size(), 2u);
  EXPECT_DOUBLE_EQ(v.holds[0].reach, 0.6);
  EXPECT_DOUBLE_EQ(v.holds[1].reach, 1.0);
  // The switch was checked with the first holder on its grasp, at the switch.
  ASSERT_EQ(m.holders.size(), 1u);
  EXPECT_EQ(m.holders[0], (std::pair<int, int>{0, 0}));
  EXPECT_EQ(m.checksAt(0.6), 1);
  // Followed exactly the claimed stretches: 0.6 + 0.4.
  EXPECT_NEAR(m.followed, 1.0, 1e-12);
}

TEST(VerifySequence, TheSearchsOwnSequenceVerifies) {
  ScriptedModel m = twoArms();
  SearchParams p;
  p.handoff_backoffs = 0;
  const auto r = searchGraspSequence(m, p);
  ASSERT_TRUE(r.complete());
  ScriptedModel fresh = twoArms();
  const auto v = verifySequence(fresh, r.holds);
  EXPECT_TRUE(v.holds_up()) << v.why;
  EXPECT_EQ(v.grasp_checks, r.switches());
}

TEST(VerifySequence, AGraspRefusedAtItsStartDoesNotVerify) {
  ScriptedModel m = twoArms();
  // Arm 1 grasp 1 starts at 0.7: at the switch (0.6) it has no IK.
  const auto v = verifySequence(m, {hold(0, 0, 0, 0.6), hold(1, 1, 0.6, 1.0)});
  EXPECT_EQ(v.status, VerifyStatus::kGraspRefused);
  EXPECT_EQ(v.failed_hold, 1);
  ASSERT_EQ(v.holds.size(), 2u);
  EXPECT_EQ(v.holds[1].verdict, GraspVerdict::kNoIk);
  EXPECT_EQ(v.follows, 1);  // nothing followed after the refusal
}

TEST(VerifySequence, AHandOffTheHolderBlocksDoesNotVerify) {
  ScriptedModel m = twoArms();
  m.clash = {{0, 0}};  // arm 0 on grasp 0 and arm 1 on grasp 0 collide
  const auto v = verifySequence(m, {hold(0, 0, 0, 0.6), hold(1, 0, 0.6, 1.0)});
  EXPECT_EQ(v.status, VerifyStatus::kGraspRefused);
  EXPECT_EQ(v.failed_hold, 1);
  EXPECT_EQ(v.holds.back().verdict, GraspVerdict::kCollision);
}

TEST(VerifySequence, AHoldReachingLessFarThanClaimedDoesNotVerify) {
  ScriptedModel m = twoArms();
  // Arm 1 could take over at 0.7, but arm 0 only carries the object to 0.6.
  const auto v = verifySequence(m, {hold(0, 0, 0, 0.7), hold(1, 0, 0.7, 1.0)});
  EXPECT_EQ(v.status, VerifyStatus::kShortReach);
  EXPECT_EQ(v.failed_hold, 0);
  ASSERT_EQ(v.holds.size(), 1u);
  EXPECT_DOUBLE_EQ(v.holds[0].reach, 0.6);
  EXPECT_EQ(v.grasp_checks, 1);
}

TEST(VerifySequence, AShortReachWithinTheToleranceCounts) {
  ScriptedModel m = twoArms();
  m.grasps[{0, 0}].hi = 0.595;  // 5 mm short of the claimed switch
  VerifyParams p;
  p.reach_tolerance = 0.01;
  EXPECT_TRUE(verifySequence(m, {hold(0, 0, 0, 0.6), hold(1, 0, 0.6, 1.0)}, p).holds_up());
  EXPECT_EQ(verifySequence(m, {hold(0, 0, 0, 0.6), hold(1, 0, 0.6, 1.0)}).status, VerifyStatus::kShortReach);
}

TEST(VerifySequence, TheLastHolderMustLetGoAtTheEnd) {
  ScriptedModel m = twoArms();
  m.cannot_let_go = {{1, 0}};
  const auto v = verifySequence(m, {hold(0, 0, 0, 0.6), hold(1, 0, 0.6, 1.0)});
  EXPECT_EQ(v.status, VerifyStatus::kCannotLetGo);
  EXPECT_EQ(v.failed_hold, 1);
}

TEST(VerifySequence, HoldsThatDoNotChainDoNotVerify) {
  ScriptedModel m = twoArms();
  EXPECT_EQ(verifySequence(m, {}).status, VerifyStatus::kEmpty);
  // A gap between 0.55 and 0.6: the object would be held by nobody.
  auto v = verifySequence(m, {hold(0, 0, 0, 0.55), hold(1, 0, 0.6, 1.0)});
  EXPECT_EQ(v.status, VerifyStatus::kBroken);
  EXPECT_EQ(v.failed_hold, 1);
  // Not from the start, not to the end, the same arm twice.
  EXPECT_EQ(verifySequence(m, {hold(0, 0, 0.1, 0.6), hold(1, 0, 0.6, 1.0)}).status, VerifyStatus::kBroken);
  EXPECT_EQ(verifySequence(m, {hold(0, 0, 0, 0.6), hold(1, 0, 0.6, 0.9)}).status, VerifyStatus::kBroken);
  m.grasps[{0, 1}] = {0.5, 1.0, 0.5};
  EXPECT_EQ(verifySequence(m, {hold(0, 0, 0, 0.6), hold(0, 1, 0.6, 1.0)}).status, VerifyStatus::kBroken);
  EXPECT_TRUE(m.checks.empty());  // the chain is checked before any model call
}

TEST(VerifySequence, RejectsABadTolerance) {
  ScriptedModel m = twoArms();
  VerifyParams p;
  p.reach_tolerance = -1;
  EXPECT_THROW((void)verifySequence(m, {hold(0, 0, 0, 1.0)}, p), InputError);
}

}  // namespace
}  // namespace regrip::manipulation
