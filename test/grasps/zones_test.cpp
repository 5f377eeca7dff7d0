// Zone values on hand-made roadmaps: a zone cut short by an obstacle at a distance
// known from the geometry, the minimum over a vertex's edges, zero where the grasp
// is infeasible or the vertex has no edges, and independence of the schedule.
#include "regrip/grasps/zones.hpp"

#include <gtest/gtest.h>

#include "fixture.hpp"

namespace regrip::grasps {
namespace {

using Eigen::Vector3d;

class Zones : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto& b = test::Bundled::get();
    set_ = test::subset(b.robot.grasps, {"aligned_194", "aligned_166", "side_110"});
    checker_ = std::make_unique<GraspChecker>(b.robot.model, b.robot.X_WR, b.puzzle.scene.world(), set_);
    graph_ = test::FrontOfCard(set_.grasps[0]).graph;  // around aligned_194 facing the card
  }
  GraspSet set_;
  std::unique_ptr<GraspChecker> checker_;
  roadmap::Graph graph_{Metric(0.05)};
};

TEST_F(Zones, ProgressBatchesAndScheduleIndependence) {
  ZoneParams params;
  params.threads = 1;
  params.batch_vertices = 2;
  std::vector<std::pair<std::size_t, std::size_t>> progress;
  const ZoneResult r = computeZones(*checker_, graph_, {}, params, [&](std::size_t d, std::size_t t) {
    progress.push_back({d, t});
  });
  ASSERT_FALSE(r.cancelled);
  ASSERT_EQ(r.records.size(), 5u * 2 * 3);
  int nonzero = 0;
  for (const auto& z : r.records) {
    nonzero += z.length > 0;
    if (z.vertex == 4) {
      EXPECT_EQ(z.length, 0.0);  // no edges
    }
  }
  EXPECT_GT(nonzero, 0);
  // Vertex 0, aligned_194, left arm: feasible (the tool 15 cm in front of the card),
  // and cut by its edge into the card where the fingertips (15 mm beyond the tool)
  // meet the card's face (1.5 mm): 0.15 - 0.015 - 0.0015; the other edges (5 and
  // 4 cm, free, see feasibility_test) are shorter still, so z = 0.04, the shortest.
  for (const auto& z : r.records)
    if (z.vertex == 0 && z.arm == 0 && z.grasp == 0) {
      EXPECT_NEAR(z.length, 0.04, 1e-12);
    }
  EXPECT_EQ(progress.back(), std::make_pair(std::size_t(5), std::size_t(5)));
  EXPECT_EQ(progress.size(), 3u);  // batches of 2

  // The same on two threads (per-task seeds: independent of the schedule).
  params.threads = 2;
  const ZoneResult r2 = computeZones(*checker_, graph_, {}, params);
  ASSERT_EQ(r2.records.size(), r.records.size());
  for (std::size_t i = 0; i < r.records.size(); ++i) EXPECT_EQ(r2.records[i].length, r.records[i].length);
}

TEST(ZoneCut, AZoneIsCutShortByAnObstacleAtAKnownDistance) {
  // aligned_194's tool faces the card 15 cm in front of it (tool z = world -x), the
  // gripper closed on the ring. Vertex 0 has two edges: 3 cm straight up (free) and
  // 5 cm along world +x, across which a wall stands whose face is D = 2 cm beyond
  // the palm's +x face (the palm spans +-0.025 m along tool z, URDF box
  // 0.09 x 0.09 x 0.05; the closed fingers +-0.01 m). Carrying the object along +x,
  // the palm meets the wall after D, so z(x0, g) = min(0.03, D) = D, within the
  // motion resolution.
  const auto& b = test::Bundled::get();
  const GraspSet set = test::subset(b.robot.grasps, {"aligned_194"});
  const double D = 0.02;
  collision::CollisionWorld world = b.puzzle.scene.world();
  world.addFixed("wall", geometry::Shape::box(Vector3d(0.02, 0.10, 0.12)),
                 Configuration(Vector3d(0.025 + D + 0.01, 0.21, 0.0), Eigen::Quaterniond::Identity()), true);
  const GraspChecker checker(b.robot.model, b.robot.X_WR, world, set);
  Eigen::Matrix3d R;
  R.col(0) = Vector3d(0, -1, 0);
  R.col(1) = Vector3d(0, 0, 1);
  R.col(2) = R.col(0).cross(R.col(1));
  const Configuration X0 =
      Configuration(Vector3d(0, 0.15, 0), Eigen::Quaterniond(R)) * set.grasps[0].grasp_pose.inverse();
  roadmap::Graph graph{Metric(0.05)};
  graph.addVertex(X0);
  graph.addVertex(Configuration(X0.p + Vector3d(0, 0, 0.03), X0.q));
  graph.addVertex(Configuration(X0.p + Vector3d(0.05, 0, 0), X0.q));
  graph.addEdge(0, 1);
  graph.addEdge(0, 2);
  const ZoneResult r = computeZones(checker, graph, {0});
  bool seen = false;
  for (const auto& z : r.records)
    if (z.arm == 0 && z.grasp == 0) {
      EXPECT_NEAR(z.length, D, checker.resolution() + 1e-9);
      seen = true;
    }
  EXPECT_TRUE(seen);
  // Without the wall the same zone is the shorter, free edge.
  const GraspChecker free_checker(b.robot.model, b.robot.X_WR, b.puzzle.scene.world(), set);
  for (const auto& z : computeZones(free_checker, graph, {0}).records)
    if (z.arm == 0 && z.grasp == 0) {
      EXPECT_NEAR(z.length, 0.03, 1e-12);
    }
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
