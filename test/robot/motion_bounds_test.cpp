// How far a link can move for given joint changes (robot/motion_bounds.hpp): a
// hand-computed chain, and no point of the PR2 model's links ever moving farther
// than its bound on random straight joint motions.
#include "regrip/robot/motion_bounds.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "regrip/core/rng.hpp"
#include "regrip/robot/workspace.hpp"
#include "robot/test_util.hpp"

namespace regrip::robot {
namespace {

// A revolute joint j1 about z at the root; link1 with a sphere of radius 0.1 centred
// 0.5 m out along x; a prismatic joint j2 along x, 1 m out on link1, stroke [0, 0.2];
// link2 with a sphere of radius 0.05 at its origin.
std::filesystem::path writeTwoJointUrdf() {
  const auto file = std::filesystem::temp_directory_path() / "regrip_motion_bounds_test.urdf";
  std::ofstream(file) << R"(<?xml version="1.0"?>
<robot name="two_joints">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <link name="link1">
    <collision><origin xyz="0.5 0 0"/><geometry><sphere radius="0.1"/></geometry></collision>
  </link>
  <joint name="j2" type="prismatic">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="1 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.2" effort="1" velocity="1"/>
  </joint>
  <link name="link2">
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
</robot>
)";
  return file;
}

TEST(LinkMotionBounds, MatchesTheHandComputedBoundsOfATwoJointChain) {
  LoadOptions options;
  options.check_home = false;
  const auto model = RobotModel::load(writeTwoJointUrdf(), {}, options);
  const LinkMotionBounds bounds(*model);
  const int link1 = model->linkIndex("link1"), link2 = model->linkIndex("link2");
  // link1's geometry reaches 0.5 + 0.1 m from j1's axis: a turn by 0.2 rad moves a
  // point at most 0.6 * 0.2.
  EXPECT_NEAR(bounds.reach(link1), 0.6, 1e-6);
  Eigen::VectorXd dq(2);
  dq << 0.2, 0.0;
  EXPECT_NEAR(bounds.displacement(link1, dq), 0.12, 1e-6);
  // link2 is at most 1 + 0.2 (offset plus stroke) from j1's axis, plus its own
  // 0.05: 1.25 per radian of j1, and 1 per metre of j2.
  dq << 0.2, 0.1;
  EXPECT_NEAR(bounds.displacement(link2, dq), 1.25 * 0.2 + 0.1, 1e-6);
  // A body held by link2 whose points are up to 0.3 m from link2's origin.
  EXPECT_NEAR(bounds.displacement(link2, dq, 0.3), 1.5 * 0.2 + 0.1, 1e-6);

  // From the state q = (0, 0): link2's sphere (radius 0.05) is centred 1 m from
  // j1's axis, and j2 can carry it 0.1 m farther over the motion: lever 1.15 instead
  // of the 1.25 that holds anywhere in j2's stroke.
  Workspace start(*model);
  start.q = Eigen::VectorXd::Zero(2);
  updateKinematics(*model, Configuration(), start);
  EXPECT_NEAR(bounds.displacementFrom(start, link2, dq), 0.1 + 1.15 * 0.2, 1e-6);
  // A body held by link2 whose points lie within 0.02 m of a centre on j1's axis
  // (reach 1.02 from link2's origin): lever 0.02 + 0.1.
  EXPECT_NEAR(bounds.displacementFrom(start, link2, dq, Eigen::Vector3d::Zero(), 0.02, 1.02), 0.1 + 0.12 * 0.2, 1e-6);
  // Never above the configuration-independent bound: a centre far off the axis.
  EXPECT_NEAR(bounds.displacementFrom(start, link2, dq, Eigen::Vector3d(5, 0, 0), 0.02, 1.02),
              bounds.displacement(link2, dq, 1.02), 1e-9);
}

TEST(LinkMotionBounds, NoPointOfThePr2ModelMovesFartherThanItsBound) {
  const auto model = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
  const LinkMotionBounds bounds(*model);
  Workspace ws(*model);
  Rng rng(11);
  const int steps = 64;
  double tightest = 0;  // the largest observed / bound ratio: the bound is not vacuous
  double tightest_from = 0, sum_from = 0, sum_fixed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::VectorXd qa = model->defaultVariables(), qb = qa;
    for (int v = 0; v < model->variableCount(); ++v) {
      const Joint& J = model->variableJoint(v);
      const double lo = std::isfinite(J.lower) ? J.lower : -M_PI, hi = std::isfinite(J.upper) ? J.upper : M_PI;
      qa[v] = rng.uniform(lo, hi);
      qb[v] = std::clamp(qa[v] + rng.uniform(-0.3, 0.3), lo, hi);
    }
    const Eigen::VectorXd dq = (qb - qa).cwiseAbs();
    ws.q = qa;
    updateKinematics(*model, Configuration(), ws);
    const std::vector<Frame> start = ws.X_WL;
    std::vector<double> moved(model->links().size(), 0.0);
    for (int k = 1; k <= steps; ++k) {
      ws.q = qa + (qb - qa) * (double(k) / steps);
      updateKinematics(*model, Configuration(), ws);
      for (std::size_t l = 0; l < model->links().size(); ++l)
        for (const auto& g : model->links()[l].collision)
          for (const auto& v : g.mesh->vertices) {
            const Eigen::Vector3d x = g.X_LG * v;
            const Eigen::Vector3d a = start[l].p + start[l].R * x, b = ws.X_WL[l].p + ws.X_WL[l].R * x;
            moved[l] = std::max(moved[l], (b - a).norm());
          }
    }
    ws.q = qa;
    updateKinematics(*model, Configuration(), ws);
    for (std::size_t l = 0; l < model->links().size(); ++l) {
      if (!model->links()[l].hasCollision()) continue;
      const double bound = bounds.displacement(int(l), dq);
      EXPECT_LE(moved[l], bound * (1 + 1e-9) + 1e-12) << model->links()[l].name << " trial " << trial;
      if (bound > 0) tightest = std::max(tightest, moved[l] / bound);
      // From the start state: still a bound, never a looser one.
      const double from = bounds.displacementFrom(ws, int(l), dq);
      EXPECT_LE(moved[l], from * (1 + 1e-9) + 1e-12) << model->links()[l].name << " trial " << trial << " (from start)";
      EXPECT_LE(from, bound * (1 + 1e-12) + 1e-15) << model->links()[l].name;
      if (from > 0) tightest_from = std::max(tightest_from, moved[l] / from);
      sum_from += from, sum_fixed += bound;
    }
  }
  EXPECT_GT(tightest, 0.3);
  EXPECT_GE(tightest_from, tightest);
  EXPECT_LT(sum_from, 0.9 * sum_fixed);  // it does tighten on the PR2's arms
}

}  // namespace
}  // namespace regrip::robot
