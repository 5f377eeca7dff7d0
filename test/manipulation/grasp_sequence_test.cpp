// The grasp-sequence search (paper III-D) against a scripted model: no IK, no
// collision checking, exact expectations about which grasps are tested, in which
// order, where hand-offs and dead ends fall.
#include "regrip/manipulation/grasp_sequence.hpp"

#include <gtest/gtest.h>

#include "manipulation/scripted_model.hpp"
#include "regrip/core/error.hpp"

namespace regrip::manipulation {
namespace {

using mock::ScriptedModel;

// The paper's rules alone: hand-off only at the holder's last feasible state.
SearchParams params(int m) {
  SearchParams p;
  p.m = m;
  p.handoff_backoffs = 0;
  return p;
}

TEST(GraspSequence, TakesTheLongestContinuationAndCountsTheFirstGraspAsASwitch) {
  ScriptedModel mdl;
  mdl.grasps[{0, 0}] = {0, 0.3, 0.9};
  mdl.grasps[{0, 1}] = {0, 0.6, 0.8};  // the longest from the start, though not the strongest
  mdl.grasps[{0, 2}] = {0, 0.5, 0.7};
  mdl.grasps[{1, 0}] = {0.5, 1.0, 0.5};
  const auto r = searchGraspSequence(mdl, params(8));
  ASSERT_TRUE(r.complete());
  ASSERT_EQ(r.holds.size(), 2u);
  EXPECT_EQ(r.holds[0].arm, 0);
  EXPECT_EQ(r.holds[0].grasp, 1);
  EXPECT_DOUBLE_EQ(r.holds[0].from, 0.0);
  EXPECT_DOUBLE_EQ(r.holds[0].to, 0.6);
  // The hand-off is at the holder's last feasible state.
  EXPECT_EQ(r.holds[1].arm, 1);
  EXPECT_DOUBLE_EQ(r.holds[1].from, 0.6);
  EXPECT_DOUBLE_EQ(r.holds[1].to, 1.0);
  EXPECT_EQ(r.switches(), 2);
  EXPECT_TRUE(r.dead_ends.empty());
  // The hand-off check saw the holder on its grasp.
  ASSERT_EQ(mdl.holders.size(), 1u);
  EXPECT_EQ(mdl.holders[0], (std::pair<int, int>{0, 1}));
}

TEST(GraspSequence, TestsOnlyTheFirstMInRankWhenOneOfThemContinues) {
  ScriptedModel mdl;
  mdl.grasps[{0, 0}] = {0, 0.4, 1.0};
  // Arm 1 at the hand-off (0.4): ten grasps; rank by strength 0.9, 0.8, ...; the
  // weakest would reach the end, the first three only to 0.5, 0.6, 0.55.
  for (int g = 0; g < 10; ++g) mdl.grasps[{1, g}] = {0.3, g == 9 ? 1.0 : 0.45, 0.9 - 0.05 * g};
  mdl.grasps[{1, 0}].hi = 0.5;
  mdl.grasps[{1, 1}].hi = 0.6;
  mdl.grasps[{1, 2}].hi = 0.55;
  mdl.grasps[{0, 1}] = {0.5, 1.0, 0.1};  // takes over from the winner at 0.6
  const auto r = searchGraspSequence(mdl, params(3));
  ASSERT_TRUE(r.complete());
  EXPECT_EQ(mdl.checksAt(0.4), 3);  // m = 3 at the hand-off
  ASSERT_GE(r.holds.size(), 2u);
  EXPECT_EQ(r.holds[1].arm, 1);
  EXPECT_EQ(r.holds[1].grasp, 1);  // the longest of the three
  EXPECT_DOUBLE_EQ(r.holds[1].to, 0.6);
  for (const auto& [a, g, s] : mdl.checks) EXPECT_FALSE(a == 1 && g == 9) << "grasp outside the first m tested";
}

TEST(GraspSequence, TestsTheRestOnlyWhenNoneOfTheFirstMContinues) {
  ScriptedModel mdl;
  mdl.grasps[{0, 0}] = {0, 0.4, 1.0};
  for (int g = 0; g < 6; ++g) mdl.grasps[{1, g}] = {0.7, 1.0, 0.9 - 0.1 * g};  // none feasible at 0.4...
  mdl.grasps[{1, 4}] = {0.3, 1.0, 0.5};                                        // ... but the fifth in rank
  const auto r = searchGraspSequence(mdl, params(2));
  ASSERT_TRUE(r.complete());
  EXPECT_EQ(mdl.checksAt(0.4), 6);  // the first 2, then the other 4
  // The first two checks at the hand-off were the two strongest.
  std::vector<int> order;
  for (const auto& [a, g, s] : mdl.checks)
    if (std::abs(s - 0.4) < 1e-12) order.push_back(g);
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(r.holds[1].grasp, 4);
}

TEST(GraspSequence, TestsTheRestInBlocksOfMAndStopsAtTheFirstBlockThatContinues) {
  // m = 2; ten grasps of arm 1 at the hand-off (0.4), by rank 0..9: none of the
  // first four is feasible there, the fifth (rank 4) and the last (rank 9) are.
  // Blocks {0, 1}, {2, 3}, {4, 5}: the third continues, so ranks 6..9 are never
  // tested (the whole rest at once would have tested all ten and taken rank 9,
  // which reaches further).
  ScriptedModel mdl;
  mdl.grasps[{0, 0}] = {0, 0.4, 1.0};
  for (int g = 0; g < 10; ++g) mdl.grasps[{1, g}] = {0.7, 1.0, 0.9 - 0.05 * g};
  mdl.grasps[{1, 4}] = {0.3, 0.8, 0.7};
  mdl.grasps[{1, 9}] = {0.3, 1.0, 0.45};
  mdl.grasps[{0, 1}] = {0.7, 1.0, 0.1};  // takes over at 0.8
  const auto r = searchGraspSequence(mdl, params(2));
  ASSERT_TRUE(r.complete());
  EXPECT_EQ(mdl.checksAt(0.4), 6);
  ASSERT_GE(r.holds.size(), 2u);
  EXPECT_EQ(r.holds[1].grasp, 4);
  for (const auto& [a, g, s] : mdl.checks) EXPECT_FALSE(a == 1 && g >= 6 && std::abs(s - 0.4) < 1e-12) << g;
}

TEST(GraspSequence, MZeroTestsEveryGraspAtOnce) {
  ScriptedModel mdl;
  mdl.grasps[{0, 0}] = {0, 0.4, 1.0};
  for (int g = 0; g < 6; ++g) mdl.grasps[{1, g}] = {0.2, 0.5 + 0.05 * g, 0.9 - 0.1 * g};
  mdl.grasps[{1, 5}].hi = 1.0;
  const auto r = searchGraspSequence(mdl, params(0));
  ASSERT_TRUE(r.complete());
  EXPECT_EQ(mdl.checksAt(0.4), 6);
  EXPECT_EQ(r.holds[1].grasp, 5);  // the weakest, but the only one reaching the end
  EXPECT_EQ(r.switches(), 2);
}

TEST(GraspSequence, BacktracksToThePreviousSelectionAndTakesItsNextOption) {
  ScriptedModel mdl;
  // From the start: A (0,0) reaches 0.6, B (0,1) reaches 0.4. Arm 1 can take
  // over at 0.4 but not at 0.6: A leads to a dead end at 0.6.
  mdl.grasps[{0, 0}] = {0, 0.6, 0.9};
  mdl.grasps[{0, 1}] = {0, 0.4, 0.8};
  mdl.grasps[{1, 0}] = {0.3, 1.0, 0.9};
  mdl.grasps[{1, 0}].hi = 1.0;
  mdl.clash.insert({0, 0});  // arm 1's grasp 0 clashes with arm 0's grasp 0 (A)
  std::vector<double> bumps;
  const auto r = searchGraspSequence(mdl, params(8), [&](double s) { bumps.push_back(s); });
  ASSERT_TRUE(r.complete());
  ASSERT_EQ(r.dead_ends.size(), 1u);
  EXPECT_DOUBLE_EQ(r.dead_ends[0], 0.6);
  EXPECT_EQ(bumps, (std::vector<double>{0.6}));  // the bump lands at the dead end
  ASSERT_EQ(r.holds.size(), 2u);
  EXPECT_EQ(r.holds[0].grasp, 1);  // B, the next option of the start
  EXPECT_DOUBLE_EQ(r.holds[1].from, 0.4);
  // Order: the start's two grasps and arm 1's at 0 (both arms rank at the start),
  // then arm 1 at 0.6 (dead end), then arm 1 at 0.4.
  ASSERT_EQ(mdl.checks.size(), 5u);
  EXPECT_DOUBLE_EQ(std::get<2>(mdl.checks[3]), 0.6);
  EXPECT_DOUBLE_EQ(std::get<2>(mdl.checks[4]), 0.4);
  // Options are not re-tested when the search comes back to a selection point.
  EXPECT_EQ(mdl.checksAt(0.0), 3);
}

TEST(GraspSequence, ASpentSelectionPointIsADeadEndInTurn) {
  ScriptedModel mdl;
  mdl.grasps[{0, 0}] = {0, 0.6, 0.9};
  mdl.grasps[{1, 0}] = {0.2, 0.8, 0.9};  // takes over at 0.6, reaches 0.8 ...
  mdl.grasps[{0, 1}] = {0.9, 1.0, 0.9};  // ... where arm 0 cannot take it back
  const auto r = searchGraspSequence(mdl, params(8));
  EXPECT_EQ(r.status, SearchStatus::kExhausted);
  // 0.8 (nothing continues), then 0.6 (its only option spent), then the start.
  EXPECT_EQ(r.dead_ends, (std::vector<double>{0.8, 0.6, 0.0}));
}

TEST(GraspSequence, GivesUpOnThePathAfterMaxDeadEnds) {
  ScriptedModel mdl;
  // Seven grasps of arm 0 from the start, each reaching a different point where
  // arm 1 cannot take over: every one is a dead end.
  for (int g = 0; g < 7; ++g) mdl.grasps[{0, g}] = {0, 0.2 + 0.1 * g, 0.9};
  mdl.grasps[{1, 0}] = {0.9, 1.0, 0.9};  // arm 1 only near the end
  std::vector<double> bumps;
  SearchParams p = params(0);
  p.max_dead_ends = 5;
  const auto r = searchGraspSequence(mdl, p, [&](double s) { bumps.push_back(s); });
  EXPECT_EQ(r.status, SearchStatus::kDeadEnds);
  EXPECT_EQ(r.stats.dead_ends, 5);
  // Longest first: dead ends at 0.8, 0.7, 0.6, 0.5, 0.4.
  ASSERT_EQ(bumps.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(bumps[k], 0.8 - 0.1 * k, 1e-12);
}

// A longer script: many grasps with staggered intervals, so the sequence needs
// several hand-offs and some backtracking.
ScriptedModel staggered() {
  ScriptedModel mdl;
  mdl.length = 2.0;
  // Grasp g of arm a covers [0.15 g + 0.05 a, that + 0.3 + 0.05 (g mod 3)]: every
  // point has a few grasps of each arm, of different reach and strength.
  for (int a = 0; a < 2; ++a)
    for (int g = 0; g < 14; ++g) {
      const double lo = 0.15 * g + 0.05 * a, hi = lo + 0.3 + 0.05 * (g % 3);
      mdl.grasps[{a, g}] = {lo, hi, 0.5 + 0.04 * ((g * 5 + a) % 11)};
    }
  mdl.clash = {{3, 4}, {6, 7}, {8, 8}};
  return mdl;
}

TEST(GraspSequence, ThreadsAndLockstepGiveTheSameHolds) {
  std::vector<std::vector<std::tuple<int, int, double, double>>> runs;
  for (auto [threads, eval] : {std::pair{1, Evaluation::kSequential}, std::pair{2, Evaluation::kSequential},
                               std::pair{1, Evaluation::kLockstep}, std::pair{2, Evaluation::kLockstep}}) {
    ScriptedModel mdl = staggered();
    SearchParams p = params(4);
    p.threads = threads;
    p.evaluation = eval;
    p.lockstep_chunk = 0.05;
    const auto r = searchGraspSequence(mdl, p);
    ASSERT_TRUE(r.complete()) << threads << " " << toString(r.status);
    std::vector<std::tuple<int, int, double, double>> h;
    for (const auto& x : r.holds) h.emplace_back(x.arm, x.grasp, x.from, x.to);
    runs.push_back(h);
  }
  ASSERT_GE(runs[0].size(), 3u);
  for (std::size_t i = 1; i < runs.size(); ++i) EXPECT_EQ(runs[i], runs[0]) << "run " << i;
}

TEST(GraspSequence, LockstepChoosesAsSequentialDoesWithTheSameWork) {
  // Three candidates from the start: two reach the end, one stops at 0.3. Every
  // loser must be followed until it stops to be known shorter, and the winner's
  // follow is the hold itself, so on an additive model lockstep does the same work
  // (1 + 1 + 0.3) as sequential evaluation; it chooses the same grasp, the better
  // rank of the two that tie at the end.
  ScriptedModel seq;
  seq.grasps[{0, 0}] = {0, 1.0, 0.9};
  seq.grasps[{0, 1}] = {0, 1.0, 0.8};
  seq.grasps[{0, 2}] = {0, 0.3, 0.7};
  ScriptedModel lock = seq;
  SearchParams p = params(8);
  const auto a = searchGraspSequence(seq, p);
  p.evaluation = Evaluation::kLockstep;
  p.lockstep_chunk = 0.1;
  const auto b = searchGraspSequence(lock, p);
  ASSERT_TRUE(a.complete() && b.complete());
  EXPECT_EQ(a.holds[0].grasp, b.holds[0].grasp);
  EXPECT_NEAR(a.stats.followed, 2.3, 1e-9);
  EXPECT_NEAR(b.stats.followed, 2.3, 1e-9);  // both end-reaching ones advance together
  EXPECT_EQ(a.holds[0].grasp, 0);            // tie at the end: the better rank
}

TEST(GraspSequence, HandsOffALittleEarlierWhenNothingContinuesAtTheLastState) {
  SearchParams p = params(8);
  p.handoff_backoffs = 2;
  p.handoff_backoff_step = 0.02;
  // Arm 0 holds to 0.6. There, arm 1's grasp 2 is refused (the holder's retreat
  // blocked, scripted at exactly 0.6); 0.02 earlier it is feasible and reaches the end.
  ScriptedModel m2;
  m2.grasps[{0, 0}] = {0, 0.6, 0.9};
  m2.grasps[{1, 2}] = {0.5, 1.0, 0.5};
  m2.refuse_at = {{1, 2, 0.6}};
  const auto r = searchGraspSequence(m2, p);
  ASSERT_TRUE(r.complete());
  ASSERT_EQ(r.holds.size(), 2u);
  EXPECT_NEAR(r.holds[1].from, 0.58, 1e-9);  // handed over 0.02 before the holder's reach
  EXPECT_EQ(r.holds[1].grasp, 2);
  // The first hold's track ends where the second begins.
  EXPECT_NEAR(r.holds[0].to, 0.58, 1e-9);
  EXPECT_NEAR(r.holds[0].track.s.back(), 0.58, 1e-9);
  // Without back-off points the same script is a dead end at 0.6.
  ScriptedModel m3 = m2;
  p.handoff_backoffs = 0;
  const auto r3 = searchGraspSequence(m3, p);
  EXPECT_FALSE(r3.complete());
  EXPECT_EQ(r3.dead_ends.front(), 0.6);
}

TEST(GraspSequence, AHolderThatCannotLetGoAtTheGoalHandsOverBeforeIt) {
  ScriptedModel mdl;
  mdl.grasps[{0, 0}] = {0, 1.0, 0.9};    // carries the object to the end ...
  mdl.cannot_let_go = {{0, 0}};          // ... but cannot release it there
  mdl.grasps[{1, 0}] = {0.9, 1.0, 0.5};  // arm 1 can take it near the end, and let go
  const auto r = searchGraspSequence(mdl, params(8));
  ASSERT_TRUE(r.complete());
  ASSERT_EQ(r.holds.size(), 2u);
  EXPECT_LT(r.holds[0].to, 1.0);
  EXPECT_EQ(r.holds[1].arm, 1);
  EXPECT_DOUBLE_EQ(r.holds[1].to, 1.0);
  EXPECT_EQ(r.stats.cannot_let_go, 1);
}

TEST(GraspSequence, RejectsBadParameters) {
  ScriptedModel mdl;
  SearchParams p;
  p.m = -1;
  EXPECT_THROW((void)searchGraspSequence(mdl, p), InputError);
  p = {};
  p.max_dead_ends = 0;
  EXPECT_THROW((void)searchGraspSequence(mdl, p), InputError);
}

}  // namespace
}  // namespace regrip::manipulation
