// Zone values on a hand-made roadmap equal the feasible lengths computed directly.
#include <gtest/gtest.h>

#include "fixture.hpp"
#include "regrip/grasps/zones.hpp"

namespace regrip::grasps {
namespace {

using Eigen::Vector3d;

class Zones : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto& b = test::Bundled::get();
    set_ = test::subset(b.robot.grasps, {"aligned_194", "aligned_166", "side_110"});
    checker_ = std::make_unique<GraspChecker>(b.robot.model, b.robot.X_WR, b.puzzle.scene.world(), set_);
    // Around a pose where aligned_194's tool faces the card 15 cm in front of it.
    Eigen::Matrix3d R;
    R.col(0) = Vector3d(0, -1, 0);
    R.col(1) = Vector3d(0, 0, 1);
    R.col(2) = R.col(0).cross(R.col(1));
    const Configuration X0 = Configuration(Vector3d(0, 0.15, 0), Eigen::Quaterniond(R)) * set_.grasps[0].grasp_pose.inverse();
    auto moved = [&](const Vector3d& d) { return Configuration(X0.p + d, X0.q); };
    graph_.addVertex(X0);
    graph_.addVertex(moved({0, -0.2, 0}));   // through the card
    graph_.addVertex(moved({0.05, 0, 0}));
    graph_.addVertex(moved({0, 0, 0.04}));
    graph_.addVertex(moved({0.3, 0.3, 0.3}));  // isolated
    graph_.addEdge(0, 1);
    graph_.addEdge(0, 2);
    graph_.addEdge(0, 3);
    graph_.addEdge(2, 3);
  }
  double direct(roadmap::VertexId v, int arm, int g, std::uint64_t seed) const {
    GraspWorkspace ws(*checker_);
    Rng rng(zoneSeed(seed, v, arm, g));
    const auto at = checkAtPose(*checker_, ws, arm, g, graph_.vertex(v), rng);
    if (!at.feasible || graph_.neighbours(v).empty()) return 0.0;
    double z = std::numeric_limits<double>::infinity();
    for (const auto& [nb, e] : graph_.neighbours(v))
      z = std::min(z, followPath(*checker_, ws, arm, g, {graph_.vertex(v), graph_.vertex(nb)}, 0.0, at.q, rng).distance);
    return z;
  }
  GraspSet set_;
  std::unique_ptr<GraspChecker> checker_;
  roadmap::Graph graph_{Metric(0.05)};
};

TEST_F(Zones, ComputedZonesEqualTheFeasibleLengthsComputedDirectly) {
  ZoneParams params;
  params.threads = 1;
  params.batch_vertices = 2;
  std::vector<std::pair<std::size_t, std::size_t>> progress;
  const ZoneResult r = computeZones(*checker_, graph_, {}, params,
                                    [&](std::size_t d, std::size_t t) { progress.push_back({d, t}); });
  ASSERT_FALSE(r.cancelled);
  ASSERT_EQ(r.records.size(), 5u * 2 * 3);
  int nonzero = 0;
  for (const auto& z : r.records) {
    EXPECT_NEAR(z.length, direct(z.vertex, z.arm, z.grasp, params.seed), 1e-12)
        << "vertex " << z.vertex << " arm " << z.arm << " grasp " << z.grasp;
    nonzero += z.length > 0;
    if (z.vertex == 4) {
      EXPECT_EQ(z.length, 0.0);  // no edges
    }
  }
  EXPECT_GT(nonzero, 0);
  // Vertex 0, aligned_194, left arm: feasible, and no longer than its shortest edge.
  for (const auto& z : r.records)
    if (z.vertex == 0 && z.arm == 0 && z.grasp == 0) {
      EXPECT_GT(z.length, 0.0);
      EXPECT_LE(z.length, 0.04 + 1e-12);
    }
  EXPECT_EQ(progress.back(), std::make_pair(std::size_t(5), std::size_t(5)));
  EXPECT_EQ(progress.size(), 3u);  // batches of 2

  // The same on two threads (per-task seeds: independent of the schedule).
  params.threads = 2;
  const ZoneResult r2 = computeZones(*checker_, graph_, {}, params);
  ASSERT_EQ(r2.records.size(), r.records.size());
  for (std::size_t i = 0; i < r.records.size(); ++i) EXPECT_EQ(r2.records[i].length, r.records[i].length);
}

TEST_F(Zones, SubsetsAndCancellation) {
  const ZoneResult some = computeZones(*checker_, graph_, {2, 4});
  ASSERT_EQ(some.records.size(), 2u * 2 * 3);
  for (const auto& z : some.records) EXPECT_TRUE(z.vertex == 2 || z.vertex == 4);
  std::atomic<bool> cancel{true};
  const ZoneResult none = computeZones(*checker_, graph_, {}, {}, {}, &cancel);
  EXPECT_TRUE(none.cancelled);
  EXPECT_TRUE(none.records.empty());
}

}  // namespace
}  // namespace regrip::grasps
