// A movable mesh placed in its object frame (docs/formats.md, "Mesh shapes"):
// `recenter: centroid` moves the mesh's vertex mean to the origin, as OMPL.app
// does with its robot mesh, so a configuration X puts a file vertex v at
// X (v - c) in both; `pose` is X_OM, the mesh frame in the object frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "regrip/core/error.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::scene {
namespace {

namespace fs = std::filesystem;

// A tetrahedron 2 cm on a side at the corner p0 = (0.10, 0.20, 0.30): vertices
// p0, p0 + 2 cm x, p0 + 2 cm y, p0 + 2 cm z, so the vertex mean is p0 + 5 mm (1, 1, 1).
const Eigen::Vector3d kP0(0.10, 0.20, 0.30);
const Eigen::Vector3d kCentroid = kP0 + Eigen::Vector3d(0.005, 0.005, 0.005);

class MeshPlacement : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("regrip_meshplace_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "tetra.obj") << "v 0.10 0.20 0.30\nv 0.12 0.20 0.30\nv 0.10 0.22 0.30\nv 0.10 0.20 0.32\n"
                                         "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// A scene with the tetrahedron as its movable object (shape keys `extra`), a
  /// 1 mm cube `probe` at `probe_at`, L = 0.02 (the tetrahedron's radius about
  /// its centroid is 0.016).
  fs::path writeScene(const std::string& extra, const Eigen::Vector3d& probe_at = {0.9, 0.9, 0.9}) {
    std::ofstream(dir_ / "scene.yaml") << "format: regrip-scene/1\nname: t\nmetric_length: 0.02\n"
                                          "motion_resolution: 0.001\nworkspace: {min: [-1, -1, -1], max: [1, 1, 1]}\n"
                                          "objects:\n"
                                          "  - {name: probe, role: fixed, shape: {type: box, size: [0.001, 0.001, "
                                          "0.001]}, pose: {p: ["
                                       << probe_at.x() << ", " << probe_at.y() << ", " << probe_at.z()
                                       << "]}}\n"
                                          "  - {name: tetra, role: movable, shape: {type: mesh, file: tetra.obj"
                                       << extra << "}}\n";
    return dir_ / "scene.yaml";
  }
  const std::vector<Eigen::Vector3d> fileVertices() const {
    return {kP0, kP0 + Eigen::Vector3d(0.02, 0, 0), kP0 + Eigen::Vector3d(0, 0.02, 0),
            kP0 + Eigen::Vector3d(0, 0, 0.02)};
  }
  fs::path dir_;
};

/// Whether `got` and `want` are the same set of points, in any order (assimp may
/// reorder), to assimp's single precision (1e-7 m here).
bool samePoints(const std::vector<Eigen::Vector3d>& got, const std::vector<Eigen::Vector3d>& want) {
  auto in = [](const Eigen::Vector3d& x, const std::vector<Eigen::Vector3d>& set) {
    return std::any_of(set.begin(), set.end(), [&](const Eigen::Vector3d& y) { return (x - y).norm() < 1e-7; });
  };
  return std::all_of(got.begin(), got.end(), [&](const auto& g) { return in(g, want); }) &&
         std::all_of(want.begin(), want.end(), [&](const auto& w) { return in(w, got); });
}

TEST_F(MeshPlacement, WithoutPlacementTheFileFrameIsTheObjectFrameAndLRefusesIt) {
  // 0.37 m from its origin with L = 0.02: the metric would not bound its points.
  try {
    (void)loadScene(writeScene(""));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "metric_length");
  }
}

TEST_F(MeshPlacement, RecenterCentroidMovesTheVertexMeanToTheOrigin) {
  const Scene s = loadScene(writeScene(", recenter: centroid"));
  std::vector<Eigen::Vector3d> want;
  for (const auto& v : fileVertices()) want.push_back(v - kCentroid);
  EXPECT_TRUE(samePoints(s.movable.shape.mesh->vertices, want));
}

TEST_F(MeshPlacement, AConfigurationMeansTheSamePoseAsInOmplApp) {
  // OMPL.app puts file vertex v at X (v - c) for the configuration X; a probe there
  // is hit, a probe where v itself would go (X v, no recentring) is not.
  const Configuration X{Eigen::Vector3d(0.3, -0.2, 0.1),
                        Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()))};
  const Eigen::Vector3d tip = kP0 + Eigen::Vector3d(0, 0, 0.02);                 // the vertex farthest up
  const Eigen::Vector3d inward = X.q * (kCentroid - tip).normalized() * 0.0008;  // just inside the tip
  EXPECT_FALSE(loadScene(writeScene(", recenter: centroid", X * (tip - kCentroid) + inward)).world().isValid(X));
  EXPECT_TRUE(loadScene(writeScene(", recenter: centroid", X * tip + inward)).world().isValid(X));
}

TEST_F(MeshPlacement, PoseIsTheMeshFrameInTheObjectFrameAfterRecentring) {
  // Recentred, then turned a quarter turn about z and lifted 1 cm: v -> R (v - c) + (0, 0, 0.01).
  const Scene s =
      loadScene(writeScene(", recenter: centroid, pose: {p: [0, 0, 0.01], rpy: [0, 0, 1.5707963267948966]}"));
  std::vector<Eigen::Vector3d> want, moved;
  for (const auto& v : fileVertices()) {
    const Eigen::Vector3d d = v - kCentroid;
    want.emplace_back(-d.y(), d.x(), d.z() + 0.01);
    moved.push_back(v - kP0);
  }
  EXPECT_TRUE(samePoints(s.movable.shape.mesh->vertices, want));
  // A pose alone: the file's corner p0 taken back to the origin by p = -p0.
  const Scene t = loadScene(writeScene(", pose: {p: [-0.10, -0.20, -0.30]}"));
  EXPECT_TRUE(samePoints(t.movable.shape.mesh->vertices, moved));
}

TEST_F(MeshPlacement, UnknownRecenterNamesTheField) {
  try {
    (void)loadScene(writeScene(", recenter: bbox"));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.field().find("recenter"), std::string::npos) << e.field();
    EXPECT_NE(std::string(e.what()).find("centroid"), std::string::npos);
  }
}

}  // namespace
}  // namespace regrip::scene
