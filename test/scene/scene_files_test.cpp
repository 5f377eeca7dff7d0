// Scene and problem files: what loads, and every kind of bad input the foundation
// issue names, each with a message that names the file and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "regrip/core/error.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::scene {
namespace {

namespace fs = std::filesystem;

class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("regrip_scene_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy(bundledPuzzleDir() / "scene.yaml", dir_ / "scene.yaml");
    fs::copy(bundledPuzzleDir() / "problems.yaml", dir_ / "problems.yaml");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  std::string read(const std::string& name) {
    std::ifstream in(dir_ / name);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  void replace(const std::string& name, const std::string& from, const std::string& to) {
    std::string s = read(name);
    const auto i = s.find(from);
    ASSERT_NE(i, std::string::npos) << from;
    s.replace(i, from.size(), to);
    write(name, s);
  }
  /// The InputError loading the puzzle throws (or validating its problems).
  InputError errorOf() {
    try {
      const Puzzle p = loadPuzzle(dir_);
      for (const auto& pr : p.problems.problems) validateProblem(p, pr);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no error";
    return InputError("", "", "");
  }
  fs::path dir_;
};

TEST_F(SceneFiles, BundledPuzzleLoads) {
  const Puzzle p = loadPuzzle(dir_);
  EXPECT_EQ(p.scene.name, "ring_card");
  EXPECT_EQ(p.scene.movable.name, "ring");
  EXPECT_EQ(p.scene.fixed.size(), 3u);
  EXPECT_EQ(p.problems.problems.size(), 4u);
  EXPECT_EQ(p.problems.get("change_obstacle").obstacles.size(), 1u);
  EXPECT_TRUE(p.scene.movable.shape.mesh->isWatertight());
  for (const auto& o : p.scene.fixed) EXPECT_TRUE(o.shape.mesh->isWatertight()) << o.name;
  EXPECT_THROW(p.problems.get("nope"), InputError);
}

TEST_F(SceneFiles, GeometryHashFollowsTheGeometry) {
  const std::string h = loadPuzzle(dir_).scene.geometryHash();
  EXPECT_EQ(h, loadPuzzle(dir_).scene.geometryHash());
  replace("scene.yaml", "radius: 0.012}   # hole A", "radius: 0.0121}   # hole A");
  EXPECT_NE(h, loadPuzzle(dir_).scene.geometryHash());
}

// Stores record the geometry hash and refuse a scene whose hash differs, so the
// value for the bundled puzzle must not move when the hashing code does: this is
// what regrip computed with its own FNV-1a loop before it used core/hash.hpp
// (commit 47554af, `regrip scene check`). It also pins the card's mesh
// (plateWithHoles), vertex for vertex.
TEST_F(SceneFiles, GeometryHashOfTheBundledPuzzleIsTheRecordedOne) {
  EXPECT_EQ(loadPuzzle(bundledPuzzleDir()).scene.geometryHash(), "bd37b73e06750222");
}

TEST_F(SceneFiles, MalformedYaml) {
  write("scene.yaml", "format: regrip-scene/1\nname: [unclosed\n");
  const auto e = errorOf();
  EXPECT_NE(std::string(e.what()).find("scene.yaml"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("malformed YAML at line"), std::string::npos);
}

TEST_F(SceneFiles, UnknownKey) {
  replace("scene.yaml", "metric_length: 0.05", "metric_length: 0.05\nmetric_lenght: 0.05");
  const auto e = errorOf();
  EXPECT_EQ(e.field(), "metric_lenght");
  EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos);
}

TEST_F(SceneFiles, NonUnitQuaternion) {
  replace("problems.yaml", "start: {p: [-0.05, 0.0, 0.095], q: [0.5, 0.5, 0.5, 0.5]}",
          "start: {p: [-0.05, 0.0, 0.095], q: [1.0, 0.5, 0.5, 0.5]}");
  const auto e = errorOf();
  EXPECT_EQ(e.field(), "problems[0].start.q");
  EXPECT_NE(e.file().find("problems.yaml"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("unit norm"), std::string::npos);
}

TEST_F(SceneFiles, NaN) {
  replace("scene.yaml", "motion_resolution: 0.0005", "motion_resolution: .nan");
  const auto e = errorOf();
  EXPECT_EQ(e.field(), "motion_resolution");
  EXPECT_NE(std::string(e.what()).find("finite"), std::string::npos);
  SetUp();
  replace("problems.yaml", "goal:  {p: [ 0.05, 0.0, 0.095]", "goal:  {p: [ .nan, 0.0, 0.095]");
  EXPECT_EQ(errorOf().field(), "problems[0].goal.p[0]");
}

TEST_F(SceneFiles, MissingMeshFile) {
  replace("scene.yaml", "shape: {type: box, size: [0.06, 0.04, 0.10]}", "shape: {type: mesh, file: stand.stl}");
  const auto e = errorOf();
  EXPECT_EQ(e.field(), "objects[2].shape.file");
  EXPECT_NE(std::string(e.what()).find("stand.stl"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
}

TEST_F(SceneFiles, MeshFileIsResolvedBesideTheScene) {
  fs::copy(fs::path(REGRIP_TEST_DATA) / "meshes" / "tetra.stl", dir_ / "stand.stl");
  replace("scene.yaml", "shape: {type: box, size: [0.06, 0.04, 0.10]}",
          "shape: {type: mesh, file: stand.stl, scale: 0.01}");
  const Puzzle p = loadPuzzle(dir_);
  EXPECT_EQ(p.scene.fixed[2].shape.mesh->triangleCount(), 4u);
}

TEST_F(SceneFiles, StartInCollision) {
  replace("problems.yaml", "start: {p: [-0.05, 0.0, 0.095], q: [0.5, 0.5, 0.5, 0.5]}",
          "start: {p: [-0.05, 0.0, 0.0], q: [0.5, 0.5, 0.5, 0.5]}");
  const auto e = errorOf();
  EXPECT_EQ(e.field(), "problems[0].start");
  EXPECT_NE(std::string(e.what()).find("in collision with 'card'"), std::string::npos);
}

TEST_F(SceneFiles, WrongFormatAndMissingFields) {
  replace("scene.yaml", "format: regrip-scene/1", "format: regrip-scene/9");
  EXPECT_EQ(errorOf().field(), "format");
  SetUp();
  replace("scene.yaml", "metric_length: 0.05\n", "");
  const auto e = errorOf();
  EXPECT_EQ(e.field(), "metric_length");
  EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos);
  SetUp();
  fs::remove(dir_ / "problems.yaml");
  EXPECT_NE(std::string(errorOf().what()).find("problems.yaml: file not found"), std::string::npos);
}

}  // namespace
}  // namespace regrip::scene
