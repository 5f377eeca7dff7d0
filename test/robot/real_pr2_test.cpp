// The real PR2 as ROS ships it (data/robots/pr2): its meshes checked as hulls only where
// the hull stays within 2 mm of the mesh (docs/robot.md, "Mesh collision"), so the
// robot keeps its shape; `hull` still forces hulls everywhere.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <fcl/narrowphase/collision.h>

#include "regrip/core/error.hpp"
#include "regrip/core/rng.hpp"
#include "regrip/robot/collision.hpp"
#include "regrip/robot/workspace.hpp"

#include "regrip/robot/mesh_collision.hpp"
#include "regrip/robot/model.hpp"
#include "test_util.hpp"

namespace regrip::robot {
namespace {

std::filesystem::path realPr2Urdf() { return test::repoData() / "robots" / "pr2" / "pr2_description" / "urdf" / "robot.xml"; }
std::filesystem::path realPr2Groups() { return test::repoData() / "robots" / "pr2" / "config" / "groups.yaml"; }

TEST(RealPr2, MeshesFarFromTheirHullsKeepTheirTriangles) {
  const auto m = RobotModel::load(realPr2Urdf(), realPr2Groups());
  EXPECT_EQ(m->meshCollision(), MeshCollision::kAuto);
  int hulls = 0, triangles = 0;
  for (const auto& link : m->links())
    for (const auto& p : link.collision) {
      if (p.kind != CollisionPrimitive::Kind::kMesh) continue;
      if (p.hull) {
        ++hulls;
        EXPECT_LE(p.hull_deviation, kAutoHullDeviation) << link.name;
      } else {
        ++triangles;
        EXPECT_GT(p.hull_deviation, kAutoHullDeviation) << link.name;
      }
    }
  // The base's hull is a box over its wheels and the space between them, 245 mm off
  // the mesh; the wrist flex links are convex castings.
  const auto base = m->links()[m->linkIndex("base_link")].collision.front();
  EXPECT_EQ(base.hull, nullptr);
  EXPECT_GT(base.hull_deviation, 0.1);
  for (const char* name : {"l_wrist_flex_link", "r_wrist_flex_link"})
    EXPECT_NE(m->links()[m->linkIndex(name)].collision.front().hull, nullptr) << name;
  EXPECT_EQ(hulls, 2);
  EXPECT_EQ(triangles, 35);
  const auto summary = summarizeMeshCollision(*m);
  EXPECT_NE(summary.str().find("base_link"), std::string::npos) << summary.str();
  EXPECT_EQ(summary.hulls, hulls);
}

TEST(RealPr2, HullModeStillForcesHulls) {
  LoadOptions o;
  o.mesh_collision = MeshCollision::kHull;
  o.check_home = false;  // the base's hull reaches the arms at home: what `auto` is for
  const auto m = RobotModel::load(realPr2Urdf(), realPr2Groups(), o);
  for (const auto& link : m->links())
    for (const auto& p : link.collision)
      if (p.kind == CollisionPrimitive::Kind::kMesh && p.mesh->triangleCount() > 0) {
        // A flat mesh has no hull; none of the PR2's is flat.
        EXPECT_NE(p.hull, nullptr) << link.name;
      }
}

// FCL's overlap test of two primitives' own geometry, no bound consulted.
bool exactOverlap(const CollisionPrimitive& a, const Frame& X_a, const CollisionPrimitive& b, const Frame& X_b) {
  auto tf = [](const Frame& X) {
    fcl::Transform3d T = fcl::Transform3d::Identity();
    T.linear() = X.R;
    T.translation() = X.p;
    return T;
  };
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a.fcl.get(), tf(X_a), b.fcl.get(), tf(X_b), request, result);
  return result.isCollision();
}

TEST(RealPr2, TestingTheHullFirstKeepsTheTrianglesAnswers) {
  // Random arm configurations: every self-collision pair judged by linksCollide (hulls
  // first where a mesh is checked as triangles) as by the triangles alone. Some pairs'
  // hulls overlap where their meshes do not: the bound is consulted and not trusted.
  const auto m = RobotModel::load(realPr2Urdf(), realPr2Groups());
  Workspace ws(*m);
  Rng rng(5);
  int collide = 0, hulls_only = 0;
  for (int trial = 0; trial < 60; ++trial) {
    ws.q = m->defaultVariables();
    for (int a = 0; a < int(m->arms().size()); ++a) setArm(*m, a, m->arm(a).chain.random(rng), ws);
    updateKinematics(*m, Configuration::identity(), ws);
    for (const auto& [a, b] : m->selfCollisionPairs()) {
      bool exact = false, bounds = false;
      for (const auto& pa : m->links()[a].collision)
        for (const auto& pb : m->links()[b].collision) {
          const Frame X_a = ws.X_WL[a] * Frame(pa.X_LG), X_b = ws.X_WL[b] * Frame(pb.X_LG);
          exact |= exactOverlap(pa, X_a, pb, X_b);
          CollisionPrimitive ha = pa, hb = pb;
          if (pa.bound) ha.fcl = pa.bound;
          if (pb.bound) hb.fcl = pb.bound;
          bounds |= exactOverlap(ha, X_a, hb, X_b);
        }
      EXPECT_EQ(linksCollide(*m, ws, a, b), exact) << m->links()[a].name << " / " << m->links()[b].name;
      EXPECT_TRUE(bounds || !exact);  // a bound contains its mesh
      collide += exact;
      hulls_only += bounds && !exact;
    }
  }
  EXPECT_GT(collide, 0);
  EXPECT_GT(hulls_only, collide);
}

TEST(RealPr2, AHomeOutsideTheSoftLimitsNamesTheJointTheValueAndTheLimits) {
  // pr2_arms' home lifts the shoulder to -0.4 rad, below the real PR2's soft limit.
  std::string groups = test::readText(realPr2Groups());
  const std::string home = "home: [1.5, -0.35,";
  ASSERT_NE(groups.find(home), std::string::npos);
  groups.replace(groups.find(home), home.size(), "home: [1.5, -0.4,");
  const auto file = std::filesystem::temp_directory_path() / "regrip_real_pr2_home_groups.yaml";
  std::ofstream(file) << groups;
  try {
    (void)RobotModel::load(realPr2Urdf(), file);
    ADD_FAILURE() << "loaded a home outside the soft limits";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "arms[0].home");
    EXPECT_NE(e.message().find("l_shoulder_lift_joint = -0.4 is outside its limits [-0.3536, 1.2963]"), std::string::npos)
        << e.message();
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace regrip::robot
