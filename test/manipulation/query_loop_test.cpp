// The outer loop over object paths (paper III-D) against a scripted world: which
// paths are asked for, where costs are bumped and unbumped, what an extraction
// failure does.
#include "regrip/manipulation/query_loop.hpp"

#include <gtest/gtest.h>

#include <deque>

#include "manipulation/scripted_model.hpp"
#include "regrip/core/error.hpp"

namespace regrip::manipulation {
namespace {

using mock::ScriptedModel;

/// Object paths come from a script, each with its scripted search model; path k
/// is tagged by its first point's x = k. Bumps and exclusions are recorded;
/// extraction fails at the scripted holds, each once. A fake clock advances one
/// second per object path.
class ScriptedWorld : public QueryWorld {
 public:
  std::vector<ScriptedModel> models;
  std::set<std::pair<int, int>> extraction_fails;  // (path, hold), each fails once
  struct Bump {
    int path;
    double s, sign;
  };
  std::vector<Bump> bumps;
  int paths_planned = 0;
  bool repeat_first = false;  // the planner gives path 0 every time (the bumps steer nothing)
  double clock = 0;

  ObjectPathCandidate planObjectPath() override {
    clock += 1.0;
    if (paths_planned >= int(models.size())) return {{}, "the roadmap has no other path"};
    const int k = repeat_first ? 0 : paths_planned;
    ++paths_planned;
    return {{Configuration({double(k), 0, 0}, Eigen::Quaterniond::Identity())}, ""};
  }
  SearchModel& searchModel(const std::vector<Configuration>& path) override { return models.at(index(path)); }
  int current() const { return repeat_first ? 0 : paths_planned - 1; }
  void bump(const std::vector<Configuration>& path, double s, double sign) override {
    bumps.push_back({index(path), s, sign});
  }
  std::vector<ObjectPathCandidate> planAlternatives(const std::vector<Configuration>&, int count) override {
    std::vector<ObjectPathCandidate> out;
    for (int i = 0; i < count && paths_planned < int(models.size()); ++i) out.push_back(planObjectPath());
    return out;
  }
  ExtractOutcome extract(const std::vector<Configuration>& path, const std::vector<Hold>& holds) override {
    const int k = index(path);
    for (int h = 0; h < int(holds.size()); ++h)
      if (extraction_fails.erase({k, h})) return {false, h, "scripted failure"};
    return {true, -1, ""};
  }
  void exclude(const std::vector<Configuration>& path, int arm, int grasp, double s) override {
    models.at(index(path)).excluded.insert({arm, grasp, std::llround(s * 1e6)});
  }
  double elapsed() const override { return clock; }

  static int index(const std::vector<Configuration>& path) { return int(std::lround(path.front().p.x())); }
  std::vector<double> bumpsOn(int path, double sign) const {
    std::vector<double> s;
    for (const auto& b : bumps)
      if (b.path == path && b.sign == sign) s.push_back(b.s);
    return s;
  }
};

/// Seven grasps of arm 0 from the start, each ending where arm 1 cannot take over.
ScriptedModel deadEndPath() {
  ScriptedModel m;
  for (int g = 0; g < 7; ++g) m.grasps[{0, g}] = {0, 0.2 + 0.1 * g, 0.9};
  m.grasps[{1, 0}] = {0.9, 1.0, 0.9};
  return m;
}

/// Arm 0 to 0.5, then arm 1 (grasp 0, or grasp 1 if 0 is refused) to the end.
ScriptedModel twoHoldPath() {
  ScriptedModel m;
  m.grasps[{0, 0}] = {0, 0.5, 0.9};
  m.grasps[{1, 0}] = {0.3, 1.0, 0.9};
  m.grasps[{1, 1}] = {0.3, 1.0, 0.5};
  return m;
}

QueryLoopParams params() {
  QueryLoopParams p;
  p.search.m = 0;
  p.unbump_points = 4;
  return p;
}

TEST(QueryLoop, PlansANewObjectPathAfterFiveDeadEnds) {
  ScriptedWorld w;
  w.models = {deadEndPath(), twoHoldPath()};
  const auto r = runQuery(w, params());
  ASSERT_TRUE(r.solved()) << r.reason;
  EXPECT_EQ(w.paths_planned, 2);
  ASSERT_EQ(r.attempts.size(), 2u);
  EXPECT_EQ(r.attempts[0].dead_ends, 5);
  EXPECT_EQ(r.attempts[0].search, SearchStatus::kDeadEnds);
  // The bumps of the first path land at its five dead ends, longest first.
  const auto b0 = w.bumpsOn(0, +1.0);
  ASSERT_EQ(b0.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(b0[k], 0.8 - 0.1 * k, 1e-12);
  EXPECT_TRUE(w.bumpsOn(0, -1.0).empty());
  // The followed path is unbumped at 4 evenly spaced points: L (i + 1/2) / 4, L = 1.
  EXPECT_EQ(w.bumpsOn(1, -1.0), (std::vector<double>{0.125, 0.375, 0.625, 0.875}));
  EXPECT_EQ(r.holds.size(), 2u);
  EXPECT_EQ(r.attempts[1].switches, 2);
}

TEST(QueryLoop, AnExtractionFailureIsADeadEndAtThatSwitch) {
  ScriptedWorld w;
  w.models = {twoHoldPath()};
  w.extraction_fails = {{0, 1}};  // the hand-off to arm 1's grasp 0 cannot be planned
  const auto r = runQuery(w, params());
  ASSERT_TRUE(r.solved()) << r.reason;
  ASSERT_EQ(r.attempts.size(), 1u);
  EXPECT_EQ(r.attempts[0].extraction_failures, 1);
  EXPECT_EQ(r.attempts[0].dead_ends, 1);
  EXPECT_EQ(r.attempts[0].searches, 2);
  EXPECT_EQ(w.bumpsOn(0, +1.0), (std::vector<double>{0.5}));  // bumped at the switch
  ASSERT_EQ(r.holds.size(), 2u);
  EXPECT_EQ(r.holds[1].grasp, 1);  // the refused grasp is not taken again there
}

TEST(QueryLoop, ExtractionFailuresCountAgainstThePathsDeadEnds) {
  ScriptedWorld w;
  w.models = {twoHoldPath(), twoHoldPath()};
  w.extraction_fails = {{0, 0}};  // path 0: the first grasp itself fails once ...
  QueryLoopParams p = params();
  p.search.max_dead_ends = 1;  // ... which is the path's one allowed dead end
  const auto r = runQuery(w, p);
  ASSERT_TRUE(r.solved()) << r.reason;
  EXPECT_EQ(w.paths_planned, 2);
  EXPECT_FALSE(r.attempts[0].solved);
  EXPECT_TRUE(r.attempts[1].solved);
}

TEST(QueryLoop, ParallelPathsAreSearchedTogetherAndTakenInOrder) {
  // Two paths a round: path 0 dead-ends, path 1 is followed. The same holds and
  // bumps as one path at a time, whatever the schedule; the bumps of path 0 land first.
  for (int run = 0; run < 3; ++run) {
    ScriptedWorld w;
    w.models = {deadEndPath(), twoHoldPath(), twoHoldPath()};
    QueryLoopParams p = params();
    p.parallel_paths = 2;
    const auto r = runQuery(w, p);
    ASSERT_TRUE(r.solved()) << r.reason;
    EXPECT_EQ(w.paths_planned, 2);  // one round: the planner's path and one alternative
    ASSERT_EQ(r.attempts.size(), 2u);
    EXPECT_EQ(r.attempts[0].dead_ends, 5);
    EXPECT_TRUE(r.attempts[1].solved);
    ASSERT_EQ(r.holds.size(), 2u);
    EXPECT_EQ(ScriptedWorld::index(r.path), 1);
    const auto b0 = w.bumpsOn(0, +1.0);
    ASSERT_EQ(b0.size(), 5u);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(b0[k], 0.8 - 0.1 * k, 1e-12);
    EXPECT_EQ(w.bumps.front().path, 0);
    EXPECT_EQ(w.bumpsOn(1, -1.0), (std::vector<double>{0.125, 0.375, 0.625, 0.875}));
  }
  // One path at a time reaches the same sequence.
  ScriptedWorld one;
  one.models = {deadEndPath(), twoHoldPath(), twoHoldPath()};
  const auto s = runQuery(one, params());
  ASSERT_TRUE(s.solved());
  EXPECT_EQ(ScriptedWorld::index(s.path), 1);
  EXPECT_EQ(s.holds.size(), 2u);
}

TEST(QueryLoop, StopsWhenTheSamePathComesBack) {
  ScriptedWorld w;
  w.models = {deadEndPath(), twoHoldPath()};
  w.repeat_first = true;
  const auto r = runQuery(w, params());
  EXPECT_EQ(r.status, QueryStatus::kPathsSpent);
  EXPECT_EQ(w.paths_planned, 2);     // asked once more, got the same path ...
  EXPECT_EQ(r.attempts.size(), 1u);  // ... and did not search it again
  EXPECT_NE(r.reason.find("same path"), std::string::npos) << r.reason;
}

TEST(QueryLoop, NoObjectPathAtAll) {
  ScriptedWorld w;
  const auto r = runQuery(w, params());
  EXPECT_EQ(r.status, QueryStatus::kNoObjectPath);
  EXPECT_NE(r.reason.find("no other path"), std::string::npos) << r.reason;
}

TEST(QueryLoop, GivesUpAfterMaxObjectPaths) {
  ScriptedWorld w;
  w.models = {deadEndPath(), deadEndPath(), deadEndPath(), twoHoldPath()};
  QueryLoopParams p = params();
  p.max_object_paths = 3;
  const auto r = runQuery(w, p);
  EXPECT_EQ(r.status, QueryStatus::kPathsSpent);
  EXPECT_EQ(w.paths_planned, 3);
  EXPECT_EQ(r.attempts.size(), 3u);
}

TEST(QueryLoop, StopsOnItsTimeBudget) {
  ScriptedWorld w;
  w.models = {deadEndPath(), deadEndPath(), twoHoldPath()};
  QueryLoopParams p = params();
  p.time_budget_s = 1.5;  // the fake clock: one second per object path
  const auto r = runQuery(w, p);
  EXPECT_EQ(r.status, QueryStatus::kTimeBudget);
  EXPECT_EQ(w.paths_planned, 2);
}

}  // namespace
}  // namespace regrip::manipulation
