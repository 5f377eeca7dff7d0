// Growing from a set of queries (roadmap/grow_session.hpp): keyframes checked
// first, chains then random queries in order, one report per completed query,
// cancel between queries. Small worlds built in code.
#include "regrip/roadmap/grow_session.hpp"

#include <gtest/gtest.h>

#include <atomic>

#include "regrip/core/error.hpp"
#include "regrip/geometry/shapes.hpp"

namespace regrip::roadmap {
namespace {

Configuration at(double x, double y) { return {{x, y, 0}, Eigen::Quaterniond::Identity()}; }

class GrowSession : public ::testing::Test {
 protected:
  GrowSession() : world_(Metric(0.01), 0.001), graph_(Metric(0.01)) {
    world_.setMovable("dot", geometry::Shape::box({0.001, 0.001, 0.001}));
    world_.setWorkspace(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5));
    params_.radius = 0.1;
    queries_.file = "q.yaml";
    queries_.chains = {{"a", {at(0, 0), at(0.2, 0), at(0.4, 0)}}, {"b", {at(0, 0.3), at(0.2, 0.3)}}};
  }
  collision::CollisionWorld world_;
  Graph graph_;
  GrowParams params_;
  GrowQueries queries_;
};

TEST_F(GrowSession, InvalidKeyframeIsRefusedNamingFileAndFieldBeforeGrowing) {
  world_.addFixed("wall", geometry::Shape::box({0.01, 0.01, 0.01}), at(0.2, 0.3));  // on b's second keyframe
  try {
    growRoadmap(world_, params_, graph_, queries_);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "q.yaml");
    EXPECT_EQ(e.field(), "chains[1].frames[1]");
    EXPECT_NE(std::string(e.what()).find("chain 'b'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(graph_.vertexCount(), 0);  // nothing grown, not even chain a
}

TEST_F(GrowSession, ChainsGrowInOrderWithOneReportPerQuery) {
  EXPECT_EQ(queries_.count(), 3);
  std::vector<std::string> labels;
  std::vector<int> indices, vertices;
  const auto r = growRoadmap(world_, params_, graph_, queries_, [&](const Graph& g, const GrowStep& s) {
    labels.push_back(s.label);
    indices.push_back(s.index);
    vertices.push_back(g.vertexCount());
    EXPECT_EQ(s.total, 3);
  });
  EXPECT_EQ(r.status, GrowSessionStatus::kCompleted);
  EXPECT_EQ(r.done, 3);
  EXPECT_EQ(labels, (std::vector<std::string>{"a 0->1", "a 1->2", "b 0->1"}));
  EXPECT_EQ(indices, (std::vector<int>{1, 2, 3}));
  // Each report sees the graph with its query in it: in empty space every query
  // is a straight edge; a's second query reuses a's middle keyframe.
  EXPECT_EQ(vertices, (std::vector<int>{2, 3, 5}));
  EXPECT_EQ(graph_.edgeCount(), 3);
}

TEST_F(GrowSession, CancelStopsBetweenQueries) {
  std::atomic<bool> cancel{false};
  int reports = 0;
  const auto r = growRoadmap(
      world_, params_, graph_, queries_,
      [&](const Graph&, const GrowStep&) {
        ++reports;
        cancel = true;  // e.g. Ctrl-C during the first query's commit
      },
      &cancel);
  EXPECT_EQ(r.status, GrowSessionStatus::kCancelled);
  EXPECT_EQ(r.done, 1);
  EXPECT_EQ(reports, 1);
  EXPECT_EQ(graph_.vertexCount(), 2);  // the first query only
}

TEST_F(GrowSession, RandomQueriesFollowTheChainsWithValidSamples) {
  world_.addFixed("block", geometry::Shape::box({0.2, 0.2, 0.2}), at(-0.3, -0.3));
  queries_.random = 2;
  queries_.sampler = SamplerKind::kUniform;
  std::vector<std::string> labels;
  const auto r = growRoadmap(world_, params_, graph_, queries_,
                             [&](const Graph&, const GrowStep& s) { labels.push_back(s.label); });
  EXPECT_EQ(r.status, GrowSessionStatus::kCompleted);
  EXPECT_EQ(labels, (std::vector<std::string>{"a 0->1", "a 1->2", "b 0->1", "random 1", "random 2"}));
  EXPECT_GT(graph_.vertexCount(), 5);
  for (const auto& X : graph_.vertices()) EXPECT_TRUE(world_.isValid(X));
}

// Problem queries (growth without an operator): one round over every problem,
// then rounds over those still not joined, each reported; an invalid problem
// endpoint is refused before anything grows.
TEST_F(GrowSession, ProblemsNotJoinedAreRetriedRoundAfterRound) {
  // A closed box shell around (0.3, 0): its inside is valid but unreachable.
  const double c = 0.3, h = 0.02, t = 0.004;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      Eigen::Vector3d size = Eigen::Vector3d::Constant(2 * h + 2 * t), p(c, 0, 0);
      size[axis] = t;
      p[axis] += sign * (h + t / 2);
      world_.addFixed("shell" + std::to_string(axis) + (sign > 0 ? "+" : "-"), geometry::Shape::box(size),
                      {p, Eigen::Quaterniond::Identity()});
    }
  queries_.chains.clear();
  queries_.problems = {{"open", at(-0.3, 0), at(-0.1, 0), nullptr}, {"boxed", at(0, 0), at(c, 0), nullptr}};
  queries_.problem_rounds = 3;
  params_.planner_check_budget = 20'000;  // the boxed query fails fast
  std::vector<std::string> labels;
  std::vector<int> totals;
  const auto r = growRoadmap(world_, params_, graph_, queries_, [&](const Graph&, const GrowStep& s) {
    labels.push_back(s.label);
    totals.push_back(s.total);
  });
  EXPECT_EQ(r.status, GrowSessionStatus::kCompleted);
  EXPECT_EQ(labels, (std::vector<std::string>{"problem open", "problem boxed", "problem boxed, round 2",
                                              "problem boxed, round 3"}));
  EXPECT_EQ(totals, (std::vector<int>{2, 2, 3, 4}));
  EXPECT_EQ(r.joined, (std::vector<std::string>{"open"}));
  EXPECT_EQ(r.unjoined, (std::vector<std::string>{"boxed"}));
}

TEST_F(GrowSession, ProblemsTheSessionDidNotReachAreReportedAsTheRoadmapHasThem) {
  queries_.chains.clear();
  queries_.problems = {{"a", at(0, 0), at(0.05, 0), nullptr}, {"b", at(0.05, 0), at(0.1, 0), nullptr}};
  ASSERT_TRUE(growRoadmap(world_, params_, graph_, queries_).unjoined.empty());  // both straight edges
  // Resumed with no time at all: nothing is grown, and both are still joined.
  queries_.time_s = 1e-12;
  int reports = 0;
  const auto r = growRoadmap(world_, params_, graph_, queries_, [&](const Graph&, const GrowStep&) { ++reports; });
  EXPECT_EQ(r.status, GrowSessionStatus::kTimeUp);
  EXPECT_EQ(reports, 0);
  EXPECT_EQ(r.joined, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(r.unjoined.empty());
}

TEST_F(GrowSession, AnInvalidProblemEndpointIsRefusedNamingTheProblem) {
  world_.addFixed("wall", geometry::Shape::box({0.01, 0.01, 0.01}), at(0.2, 0.3));
  queries_.chains.clear();
  queries_.file = "problems.yaml";
  queries_.problems = {{"p", at(0, 0), at(0.2, 0.3), nullptr}};
  try {
    growRoadmap(world_, params_, graph_, queries_);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "problems.yaml");
    EXPECT_EQ(e.field(), "problems.p.goal");
  }
  EXPECT_EQ(graph_.vertexCount(), 0);
}

TEST(Samplers, KindsByNameAndSamplesAreValid) {
  EXPECT_EQ(samplerKindFromName("uniform"), SamplerKind::kUniform);
  EXPECT_EQ(samplerKindFromName("gaussian"), SamplerKind::kGaussian);
  EXPECT_EQ(samplerKindFromName("bridge"), SamplerKind::kBridge);
  try {
    samplerKindFromName("sobol", "--sampler");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--sampler");
  }
  collision::CollisionWorld world(Metric(0.01), 0.001);
  world.setMovable("dot", geometry::Shape::box({0.01, 0.01, 0.01}));
  world.setWorkspace(Eigen::Vector3d::Constant(-0.1), Eigen::Vector3d::Constant(0.1));
  world.addFixed("slab", geometry::Shape::box({0.2, 0.2, 0.02}), Configuration::identity());
  for (const auto kind : {SamplerKind::kUniform, SamplerKind::kGaussian}) {
    ValidConfigurationSampler s(world, kind);
    for (int i = 0; i < 20; ++i) {
      const auto X = s.next();
      ASSERT_TRUE(X) << toString(kind);
      EXPECT_TRUE(world.isValid(*X)) << toString(kind);
    }
  }
}

}  // namespace
}  // namespace regrip::roadmap
