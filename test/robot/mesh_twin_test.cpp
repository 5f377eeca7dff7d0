// The mesh twin of pr2_arms (test/data/robot/pr2_twin, made by `regrip robot export-meshes`)
// against the capsule robot it was made from (docs/robot.md, "Mesh collision"): same links,
// frames and joints; the same answers on many sampled configurations, except within the
// tessellation tolerance. The twin's meshes are circumscribed (they contain the primitives), so
// the twin may report a collision the capsule robot does not, only where the capsule robot's
// bodies are closer than the meshes stand out; it never misses one when checked as hulls.
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "regrip/collision/world.hpp"
#include "regrip/core/rng.hpp"
#include "regrip/geometry/mesh_io.hpp"
#include "regrip/geometry/shapes.hpp"
#include "regrip/robot/collision.hpp"
#include "regrip/robot/mesh_export.hpp"
#include "regrip/robot/model.hpp"
#include "regrip/robot/workspace.hpp"
#include "test_util.hpp"

namespace regrip::robot {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

fs::path twinDir() { return test::testData() / "robot" / "pr2_twin"; }
fs::path twinUrdf() { return twinDir() / "urdf" / "pr2_arms.urdf"; }
fs::path twinGroups() { return twinDir() / "config" / "groups.yaml"; }

fcl::Transform3d toFcl(const Frame& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = X.R;
  T.translation() = X.p;
  return T;
}

double distance(const fcl::CollisionGeometry<double>* a, const Frame& X_a, const fcl::CollisionGeometry<double>* b,
                const Frame& X_b) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(a, toFcl(X_a), b, toFcl(X_b), request, result);
  return std::max(0.0, result.min_distance);
}

// Distance between the capsule robot's links a and b (their primitives).
double linkDistance(const RobotModel& m, const Workspace& ws, int a, int b) {
  double d = 1e9;
  for (const auto& pa : m.links()[a].collision)
    for (const auto& pb : m.links()[b].collision)
      d = std::min(d, distance(pa.fcl.get(), ws.X_WL[a] * Frame(pa.X_LG), pb.fcl.get(), ws.X_WL[b] * Frame(pb.X_LG)));
  return d;
}

double bodyDistance(const RobotModel& m, const Workspace& ws, int a, const fcl::CollisionGeometry<double>* body,
                    const Frame& X_WB) {
  double d = 1e9;
  for (const auto& pa : m.links()[a].collision)
    d = std::min(d, distance(pa.fcl.get(), ws.X_WL[a] * Frame(pa.X_LG), body, X_WB));
  return d;
}

class MeshTwin : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    capsule_ = RobotModel::load(test::pr2Urdf(), test::pr2Groups());
    hull_ = RobotModel::load(twinUrdf(), twinGroups());
    LoadOptions mesh;
    mesh.mesh_collision = MeshCollision::kMesh;
    bvh_ = RobotModel::load(twinUrdf(), twinGroups(), mesh);
  }
  static void TearDownTestSuite() { capsule_.reset(), hull_.reset(), bvh_.reset(); }

  // How far each twin link's mesh stands out of the capsule link: the largest distance of its
  // vertices from the link's primitives. Every link of pr2_arms is convex (one primitive, or a
  // capsule), so this bounds every point of the twin's hull, not only its vertices.
  static std::vector<double> outwardDeviation() {
    std::vector<double> dev(capsule_->links().size(), 0);
    const fcl::Sphered point(1e-12);
    for (std::size_t l = 0; l < dev.size(); ++l)
      for (const auto& p : hull_->links()[l].collision)
        for (const auto& v : p.mesh->vertices) {
          double d = 1e9;
          for (const auto& q : capsule_->links()[l].collision)
            d = std::min(d, distance(&point, Frame(Configuration(p.X_LG * v, Eigen::Quaterniond::Identity())),
                                     q.fcl.get(), Frame(q.X_LG)));
          dev[l] = std::max(dev[l], d);
        }
    return dev;
  }

  static inline std::shared_ptr<const RobotModel> capsule_, hull_, bvh_;
};

TEST_F(MeshTwin, SameLinksFramesAndJointsAboutThirtyThousandTriangles) {
  ASSERT_EQ(hull_->links().size(), capsule_->links().size());
  ASSERT_EQ(hull_->variableCount(), capsule_->variableCount());
  std::size_t triangles = 0;
  for (std::size_t l = 0; l < capsule_->links().size(); ++l) {
    const Link &c = capsule_->links()[l], &t = hull_->links()[l];
    EXPECT_EQ(t.name, c.name);
    EXPECT_EQ(t.hasCollision(), c.hasCollision()) << c.name;
    if (!t.hasCollision()) continue;
    ASSERT_EQ(t.collision.size(), 1u) << c.name;  // one mesh per link
    EXPECT_EQ(t.collision[0].kind, CollisionPrimitive::Kind::kMesh);
    EXPECT_GT(t.collision[0].mesh->volume(), 0) << c.name;  // closed, facing outwards
    triangles += t.collision[0].mesh->triangleCount();
  }
  EXPECT_GT(triangles, 25000u);
  EXPECT_LT(triangles, 35000u);
  Rng rng(3);
  Workspace wc(*capsule_), wt(*hull_);
  for (int s = 0; s < 20; ++s) {
    for (int v = 0; v < capsule_->variableCount(); ++v) {
      const Joint& J = capsule_->variableJoint(v);
      wc.q[v] = wt.q[v] = std::isfinite(J.lower) ? rng.uniform(J.lower, J.upper) : rng.uniform(-3, 3);
    }
    updateKinematics(*capsule_, Configuration(), wc);
    updateKinematics(*hull_, Configuration(), wt);
    for (std::size_t l = 0; l < wc.X_WL.size(); ++l) {
      EXPECT_LT((wc.X_WL[l].p - wt.X_WL[l].p).norm(), 1e-12);
      EXPECT_LT((wc.X_WL[l].R - wt.X_WL[l].R).norm(), 1e-12);
    }
  }
}

TEST_F(MeshTwin, HullsOfOnePrimitiveAreTheirMeshCapsulesBridgeTheirSeams) {
  // A link of one primitive is one convex tessellation: its hull is the mesh itself, up to the
  // STL's 32-bit floats. A capsule link is three (a prism and two UV spheres, circumscribed with
  // different segment counts): their union is not quite convex at the seams, where the hull
  // bridges the creases by less than the chord tolerance's order (0.2 mm).
  for (std::size_t l = 0; l < hull_->links().size(); ++l)
    for (const auto& p : hull_->links()[l].collision) {
      const std::string& name = hull_->links()[l].name;
      ASSERT_NE(p.hull, nullptr) << name;
      EXPECT_LE(p.hull->vertices.size(), p.mesh->vertices.size()) << name;
      if (capsule_->links()[l].collision.size() == 1)
        EXPECT_LT(p.hull_deviation, 1e-6) << name;
      else
        EXPECT_LT(p.hull_deviation, 0.5e-3) << name;
    }
  for (const auto& link : bvh_->links())
    for (const auto& p : link.collision) EXPECT_EQ(p.hull, nullptr) << link.name;
}

TEST_F(MeshTwin, TessellationStandsOutAboutTwoChordTolerances) {
  // Made with the default tessellation (0.2 mm chords, circumscribed). A UV sphere's triangle
  // spans a chord along its latitude and one along its meridian, so its plane sags about two
  // chord tolerances below its corners: scaled out to touch the sphere, the corners stand out as
  // much, r (r / d_min - 1) with d_min the nearest face plane of the inscribed mesh.
  const auto dev = outwardDeviation();
  double worst = 0;
  for (std::size_t l = 0; l < dev.size(); ++l) {
    EXPECT_LT(dev[l], 2.1 * 0.2e-3) << capsule_->links()[l].name;
    worst = std::max(worst, dev[l]);
  }
  EXPECT_GT(worst, 0.2e-3);  // the spheres' corners do stand out beyond one chord tolerance
}

TEST_F(MeshTwin, AgreesWithTheCapsuleRobotExceptWithinTheTessellationTolerance) {
  // A card-like plate in front of the robot and a ring-like block held nowhere: the arms sweep
  // through them, themselves and each other in random configurations.
  collision::CollisionWorld world(Metric(0.05), 0.0005);
  geometry::PlateParams plate;
  plate.holes = {{{-0.05, 0.0}, 0.03}, {{0.05, 0.0}, 0.03}};
  world.addFixed(
      "card", geometry::Shape::fromMesh(geometry::plateWithHoles(plate)),
      Configuration(Vector3d(0.6, 0, 0.85), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()))));
  world.setMovable("block", geometry::Shape::box(Vector3d(0.06, 0.02, 0.1)));
  const Configuration X_WO(Vector3d(0.5, 0.2, 0.9), Eigen::Quaterniond::Identity());
  const RobotCollisionChecker cc(capsule_, world), ch(hull_, world), cb(bvh_, world);
  const auto dev = outwardDeviation();
  const auto* card = world.fixedBodies().at(0).shape->fcl();
  const Frame X_WC(world.fixedBodies().at(0).X_WB);
  const auto* block = world.movable().shape->fcl();

  Rng rng(11);
  Workspace wc(*capsule_), wh(*hull_), wb(*bvh_);
  int collisions = 0, hull_only = 0, bvh_only = 0, capsule_only_bvh = 0;
  const int kSamples = 3000;
  for (int s = 0; s < kSamples; ++s) {
    for (int v = 0; v < capsule_->variableCount(); ++v) {
      const Joint& J = capsule_->variableJoint(v);
      wc.q[v] = std::isfinite(J.lower) ? rng.uniform(J.lower, J.upper) : rng.uniform(-3, 3);
    }
    wh.q = wb.q = wc.q;
    updateKinematics(*capsule_, Configuration(), wc);
    updateKinematics(*hull_, Configuration(), wh);
    updateKinematics(*bvh_, Configuration(), wb);
    const auto rc = cc.check(wc, &X_WO), rh = ch.check(wh, &X_WO), rb = cb.check(wb, &X_WO);
    collisions += !rc.free;
    // The capsule robot's distance between the pair the twin reported.
    auto gap = [&](const CollisionReport& r) {
      const int a = capsule_->linkIndex(r.a), b = capsule_->linkIndex(r.b);
      if (b >= 0) return std::pair{linkDistance(*capsule_, wc, a, b), dev[a] + dev[b]};
      if (r.b == "card") return std::pair{bodyDistance(*capsule_, wc, a, card, X_WC), dev[a]};
      return std::pair{bodyDistance(*capsule_, wc, a, block, Frame(X_WO)), dev[a]};
    };
    // Hulls contain the primitives: never free where the capsule robot collides.
    EXPECT_FALSE(!rc.free && rh.free) << "sample " << s << ": capsule robot " << rc.str();
    if (rc.free && !rh.free) {
      ++hull_only;
      const auto [d, tol] = gap(rh);
      EXPECT_LE(d, tol + 1e-9) << "sample " << s << ": twin (hull) " << rh.str();
    }
    if (rc.free && !rb.free) {
      ++bvh_only;
      const auto [d, tol] = gap(rb);
      EXPECT_LE(d, tol + 1e-9) << "sample " << s << ": twin (mesh) " << rb.str();
    }
    // Triangles test surfaces: a body wholly inside another is missed (docs/robot.md).
    if (!rc.free && rb.free) ++capsule_only_bvh;
  }
  // The samples exercise collisions at all, and disagreements stay rare.
  EXPECT_GT(collisions, kSamples / 10);
  EXPECT_LT(hull_only, kSamples / 100);
  EXPECT_LT(bvh_only, kSamples / 100);
  EXPECT_LT(capsule_only_bvh, kSamples / 100);
  std::printf(
      "[ info ] %d of %d samples collide (capsules); twin only: %d as hulls, %d as meshes; "
      "capsules only: 0 as hulls, %d as meshes\n",
      collisions, kSamples, hull_only, bvh_only, capsule_only_bvh);
}

TEST_F(MeshTwin, TheBundledMeshesAreWhatTheGeneratorWrites) {
  // The twin's meshes are generated (`regrip robot export-meshes`, defaults); regenerate them and
  // compare byte for byte, so the committed files and the generator cannot drift apart.
  const fs::path out = fs::temp_directory_path() / "regrip_mesh_twin_test";
  fs::remove_all(out);
  MeshTwinParams params;
  params.groups = test::pr2Groups();
  params.package = "regrip_pr2_twin_description";  // package.xml's name, not the folder's
  const auto r = writeMeshTwin(test::pr2Urdf(), out, params);
  ASSERT_FALSE(r.meshes.empty());
  for (const auto& m : r.meshes) {
    const fs::path bundled = twinDir() / "meshes" / m.file.filename();
    ASSERT_TRUE(fs::exists(bundled)) << bundled;
    std::ifstream a(m.file, std::ios::binary), b(bundled, std::ios::binary);
    const std::string sa((std::istreambuf_iterator<char>(a)), {}), sb((std::istreambuf_iterator<char>(b)), {});
    EXPECT_TRUE(sa == sb) << m.file.filename() << " differs from the bundled one";
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace regrip::robot
