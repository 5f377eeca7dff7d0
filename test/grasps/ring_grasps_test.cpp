// The ring grasp generator: the hand-written bundled set is its default layout, and
// the finer sets have the counts and geometry worked out by hand (points on the
// tube's centre circle at the spaced angles, rolls about the approach axis).
#include "regrip/grasps/ring_grasps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "fixture.hpp"
#include "regrip/core/error.hpp"

namespace regrip::grasps {
namespace {

using Eigen::Vector3d;
constexpr double kDeg = 3.14159265358979323846 / 180;

// The bundled file's own values: 6 decimals for positions and quaternions.
TEST(RingGrasps, TheDefaultParametersGiveTheHandWrittenSet) {
  const auto& b = test::Bundled::get();
  const GraspSet file = loadGraspSet(test::repoData() / "puzzles" / "ring_card" / "grasps.yaml");
  const GraspSet made = makeRingGraspSet(ringGraspParamsFor(b.puzzle));
  EXPECT_EQ(made.object, file.object);
  ASSERT_EQ(made.grasps.size(), file.grasps.size());
  ASSERT_EQ(made.grasps.size(), 24u);
  for (std::size_t i = 0; i < file.grasps.size(); ++i) {
    const Grasp& f = file.grasps[i];
    const Grasp& m = made.grasps[i];
    EXPECT_EQ(m.id, f.id);
    EXPECT_EQ(m.arms, f.arms) << f.id;
    EXPECT_LT((m.grasp_pose.p - f.grasp_pose.p).norm(), 1e-6) << f.id;
    // The same rotation (q and -q are one rotation).
    EXPECT_LT((m.grasp_pose.q.toRotationMatrix() - f.grasp_pose.q.toRotationMatrix()).norm(), 3e-6) << f.id;
    EXPECT_EQ(m.opening, f.opening) << f.id;
    EXPECT_EQ(m.pre_grasp_opening, f.pre_grasp_opening) << f.id;
    EXPECT_EQ(m.pre_grasp_approach.direction, f.pre_grasp_approach.direction) << f.id;
    EXPECT_EQ(m.pre_grasp_approach.desired_distance, f.pre_grasp_approach.desired_distance) << f.id;
    EXPECT_EQ(m.pre_grasp_approach.min_distance, f.pre_grasp_approach.min_distance) << f.id;
    EXPECT_EQ(m.post_grasp_retreat.direction, f.post_grasp_retreat.direction) << f.id;
    EXPECT_EQ(m.post_grasp_retreat.desired_distance, f.post_grasp_retreat.desired_distance) << f.id;
    EXPECT_EQ(m.post_grasp_retreat.min_distance, f.post_grasp_retreat.min_distance) << f.id;
    EXPECT_EQ(m.quality, f.quality) << f.id;
  }
}

// 96 points from 25 to 335 degrees: 310 / 95 degrees apart; two kinds, two rolls.
TEST(RingGrasps, AFinerSetHasItsPointsOnTheCentreCircleAndItsRollsAboutTheApproach) {
  RingGraspParams p;
  p.radius = 0.05;
  p.points_along = 96;
  p.rolls_deg = {0, 180};
  const GraspSet set = makeRingGraspSet(p);
  ASSERT_EQ(set.grasps.size(), 2u * 96 * 2);
  std::map<std::string, const Grasp*> by_id;
  for (const auto& g : set.grasps) by_id[g.id] = &g;
  EXPECT_EQ(by_id.size(), set.grasps.size());  // ids unique
  for (int k = 0; k < 96; ++k) {
    const double deg = 25 + k * 310.0 / 95;
    const Vector3d point(0.05 * std::cos(deg * kDeg), 0.05 * std::sin(deg * kDeg), 0);
    const Vector3d radial = point / 0.05, axis = Vector3d::UnitZ();
    for (int kind = 0; kind < 2; ++kind)
      for (int r = 0; r < 2; ++r) {
        // kind, then point, then roll.
        const Grasp& g = set.grasps[std::size_t((kind * 96 + k) * 2 + r)];
        char want[40];
        std::snprintf(want, sizeof want, "%s_%03ld%s", kind == 0 ? "aligned" : "side", std::lround(deg),
                      r ? "_r180" : "");
        EXPECT_EQ(g.id, want);
        EXPECT_LT((g.grasp_pose.p - point).norm(), 1e-12) << g.id;
        const Eigen::Matrix3d R = g.grasp_pose.q.toRotationMatrix();
        // Approach: aligned radially inwards, side down the axis; a roll keeps it.
        const Vector3d approach = kind == 0 ? Vector3d(-radial) : Vector3d(-axis);
        EXPECT_LT((R.col(0) - approach).norm(), 1e-12) << g.id;
        // Closing: along the axis (aligned) or radial (side); turned over by the 180 roll.
        const Vector3d closing = (kind == 0 ? axis : radial) * (r ? -1.0 : 1.0);
        EXPECT_LT((R.col(1) - closing).norm(), 1e-12) << g.id;
        EXPECT_EQ(g.arms, (std::vector<std::string>{"left", "right"}));
      }
  }
}

// A 30 degree roll of the aligned grasp at 90 degrees (at (0, R, 0), approaching
// along -y, closing along +z, tool z = x cross y = -y cross z = -x): turned about the
// approach by +30 degrees, the closing direction goes cos 30 z + sin 30 (tool z).
TEST(RingGrasps, ARollTurnsTheFingersAboutTheApproachAxisRightHanded) {
  const Configuration X = ringGraspPose(0.05, RingGraspKind::kAligned, 90 * kDeg, 30 * kDeg);
  const Eigen::Matrix3d R = X.q.toRotationMatrix();
  EXPECT_LT((X.p - Vector3d(0, 0.05, 0)).norm(), 1e-15);
  EXPECT_LT((R.col(0) - Vector3d(0, -1, 0)).norm(), 1e-12);
  EXPECT_LT((R.col(1) - Vector3d(-0.5, 0, std::sqrt(3) / 2)).norm(), 1e-12);
}

TEST(RingGrasps, AWrittenSetReadsBackTheSame) {
  RingGraspParams p;
  p.points_along = 5;
  p.rolls_deg = {0, 180};
  const GraspSet set = makeRingGraspSet(p);
  const auto file = std::filesystem::temp_directory_path() / "regrip_ring_grasps_test.yaml";
  writeGraspSet(set, file, "a test set\nsecond line");
  const GraspSet back = loadGraspSet(file);
  std::filesystem::remove(file);
  ASSERT_EQ(back.grasps.size(), set.grasps.size());
  EXPECT_EQ(back.object, set.object);
  for (std::size_t i = 0; i < set.grasps.size(); ++i) {
    EXPECT_EQ(back.grasps[i].id, set.grasps[i].id);
    EXPECT_EQ(back.grasps[i].arms, set.grasps[i].arms);
    EXPECT_LT((back.grasps[i].grasp_pose.p - set.grasps[i].grasp_pose.p).norm(), 1e-15);
    EXPECT_LT(back.grasps[i].grasp_pose.q.angularDistance(set.grasps[i].grasp_pose.q), 1e-12);
    EXPECT_EQ(back.grasps[i].post_grasp_retreat.direction, Vector3d(-1, 0, 0));
  }
}

TEST(RingGrasps, SizesPerArmSplitIntoPointsAndRolls) {
  const RingGraspParams base;
  for (auto [per_arm, points, rolls] : {std::tuple{24, 12, 1}, std::tuple{96, 24, 2}, std::tuple{384, 96, 2}}) {
    const RingGraspParams p = ringGraspsPerArm(base, per_arm);
    EXPECT_EQ(p.points_along, points);
    EXPECT_EQ(int(p.rolls_deg.size()), rolls);
    const GraspSet set = makeRingGraspSet(p);
    EXPECT_EQ(int(set.forArm("left").size()), per_arm);
    EXPECT_EQ(int(set.forArm("right").size()), per_arm);
  }
  EXPECT_THROW((void)ringGraspsPerArm(base, 50), InputError);  // from 48 on: a multiple of 4
  EXPECT_THROW((void)ringGraspsPerArm(base, 23), InputError);
}

TEST(RingGrasps, InvalidParametersAreRefusedNamingTheField) {
  RingGraspParams p;
  p.points_along = 0;
  try {
    (void)makeRingGraspSet(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "points_along");
  }
  p.points_along = 3;
  p.rolls_deg = {0, 360};
  try {
    (void)makeRingGraspSet(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "rolls");
  }
}

}  // namespace
}  // namespace regrip::grasps
