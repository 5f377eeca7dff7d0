// Suggestion strengths and their order on a hand-made case (paper section III-B).
#include "regrip/grasps/suggestions.hpp"

#include <gtest/gtest.h>

namespace regrip::grasps {
namespace {

TEST(Suggestions, StrengthIsTheBestZoneOverDistanceAmongTheKNearest) {
  roadmap::Graph g{Metric(0.05)};
  g.addVertex(Configuration(Eigen::Vector3d(0, 0, 0), Eigen::Quaterniond::Identity()));
  g.addVertex(Configuration(Eigen::Vector3d(0.1, 0, 0), Eigen::Quaterniond::Identity()));
  g.addVertex(Configuration(Eigen::Vector3d(0.3, 0, 0), Eigen::Quaterniond::Identity()));
  ZoneTable z(3, 2, 3);
  z.set(0, 0, 0, 0.01);
  z.set(1, 0, 0, 0.05);
  z.set(0, 0, 1, 0.03);
  z.set(2, 0, 2, 1.0);  // strong, but at the far vertex
  z.set(0, 1, 0, 0.02);
  const Configuration y(Eigen::Vector3d(0.02, 0, 0), Eigen::Quaterniond::Identity());

  GraspSelectionParams p;
  p.k = 2;
  auto s = suggestGrasps(g, z, y, p);
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[0].arm, 0);
  EXPECT_EQ(s[0].grasp, 0);
  EXPECT_NEAR(s[0].strength, 0.05 / 1.08, 1e-12);  // from vertex 1, not 0.01 / 1.02 from vertex 0
  EXPECT_EQ(s[1].grasp, 1);
  EXPECT_NEAR(s[1].strength, 0.03 / 1.02, 1e-12);
  EXPECT_EQ(s[2].arm, 1);
  EXPECT_NEAR(s[2].strength, 0.02 / 1.02, 1e-12);
  // Zeros last, in (arm, grasp) order.
  EXPECT_EQ(s[3].strength, 0.0);
  EXPECT_EQ(std::make_pair(s[3].arm, s[3].grasp), std::make_pair(0, 2));
  EXPECT_EQ(std::make_pair(s[5].arm, s[5].grasp), std::make_pair(1, 2));

  // With k = 3 the far vertex counts, and its grasp comes first.
  p.k = 3;
  s = suggestGrasps(g, z, y, p);
  EXPECT_EQ(s[0].grasp, 2);
  EXPECT_NEAR(s[0].strength, 1.0 / 1.28, 1e-12);
  // One arm only.
  s = suggestGrasps(g, z, y, p, 1);
  ASSERT_EQ(s.size(), 3u);
  for (const auto& x : s) EXPECT_EQ(x.arm, 1);
}

TEST(Suggestions, ParametersAreChecked) {
  GraspSelectionParams p;
  EXPECT_EQ(p.k, 5);
  EXPECT_EQ(p.m, 8);
  p.k = 0;
  EXPECT_THROW(p.validate(), std::logic_error);
  EXPECT_THROW(ZoneTable(1, 1, 1).at(1, 0, 0), std::logic_error);
}

TEST(Suggestions, TableFromStoreRecords) {
  const ZoneTable t = ZoneTable::fromRecords({{0, 1, 2, 0.5}, {1, 0, 0, 0.25}}, 2, 2, 3);
  EXPECT_EQ(t.at(0, 1, 2), 0.5);
  EXPECT_EQ(t.at(1, 0, 0), 0.25);
  EXPECT_EQ(t.at(1, 1, 1), 0.0);
}

}  // namespace
}  // namespace regrip::grasps
