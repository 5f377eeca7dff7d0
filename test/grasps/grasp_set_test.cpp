// The grasp-set format and the bundled ring set.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "fixture.hpp"
#include "regrip/core/error.hpp"

namespace regrip::grasps {
namespace {

namespace fs = std::filesystem;

TEST(GraspSet, TheRingSetHas24GraspsPerArmOnTheTubeAwayFromTheGap) {
  const auto& b = test::Bundled::get();
  const GraspSet& set = b.robot.grasps;
  EXPECT_EQ(set.object, "ring");
  EXPECT_EQ(set.forArm("left").size(), 24u);
  EXPECT_EQ(set.forArm("right").size(), 24u);
  int aligned = 0, side = 0;
  for (const auto& g : set.grasps) {
    const Eigen::Vector3d p = g.grasp_pose.p;
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.05, 1e-5) << g.id;  // on the tube's centre line
    EXPECT_NEAR(p.z(), 0.0, 1e-9);
    EXPECT_GT(std::abs(std::atan2(p.y(), p.x())), 0.3) << g.id;  // away from the gap around +x
    const Eigen::Matrix3d R = g.grasp_pose.q.toRotationMatrix();
    const Eigen::Vector3d tangent(-p.y(), p.x(), 0);
    EXPECT_NEAR(R.col(0).dot(tangent.normalized()), 0.0, 1e-5) << "approach must be across the tube";
    EXPECT_NEAR(R.col(1).dot(tangent.normalized()), 0.0, 1e-5) << "closing must be across the tube";
    aligned += g.id.rfind("aligned", 0) == 0;
    side += g.id.rfind("side", 0) == 0;
    EXPECT_NEAR(g.opening, 0.008, 1e-12);
  }
  EXPECT_EQ(aligned, 12);
  EXPECT_EQ(side, 12);
  EXPECT_EQ(set.hash(), loadGraspSet(set.file).hash());
}

class GraspFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("regrip_grasp_file_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* f : {"scene.yaml", "problems.yaml", "robot.yaml"})
      fs::copy_file(test::repoData() / "puzzles" / "ring_card" / f, dir_ / f);
    // robot.yaml's relative paths point at ../../robots: keep them valid.
    std::ifstream in(dir_ / "robot.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    in.close();
    const std::string robots = (test::repoData() / "robots").string();
    for (std::size_t p; (p = text.find("../../robots")) != std::string::npos;) text.replace(p, 12, robots);
    std::ofstream(dir_ / "robot.yaml") << text;
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& body) {
    std::ofstream(dir_ / "grasps.yaml") << "format: regrip-grasps/1\nobject: ring\n" << body;
  }
  InputError error() {
    try {
      (void)loadPuzzleRobot(scene::loadPuzzle(dir_));
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no InputError";
    return InputError("", "", "");
  }
  fs::path dir_;
};

TEST_F(GraspFile, ErrorsNameTheFileAndTheField) {
  write("grasps:\n  - id: a\n    grasp_pose: {p: [0, 0, 0], q: [1, 0, 0, 0]}\n");
  EXPECT_EQ(error().field(), "grasps[0].grasp_posture");
  write("grasps:\n  - id: a\n    grasp_pose: {p: [0, 0, 0], q: [2, 0, 0, 0]}\n    grasp_posture: {opening: 0.01}\n");
  EXPECT_EQ(error().field(), "grasps[0].grasp_pose.q");
  write("grasps:\n  - id: a\n    arms: [middle]\n    grasp_pose: {p: [0, 0, 0]}\n    grasp_posture: {opening: 0.01}\n");
  EXPECT_EQ(error().field(), "grasps[0].arms[0]");
  write("grasps:\n  - id: a\n    grasp_pose: {p: [0, 0, .nan]}\n    grasp_posture: {opening: 0.01}\n");
  EXPECT_EQ(error().field(), "grasps[0].grasp_pose.p[2]");
  write("grasps:\n  - id: a\n    grasp_pose: {p: [0, 0, 0]}\n    grasp_posture: {opening: 0.5}\n");
  EXPECT_EQ(error().field(), "grasps[0].pre_grasp_posture.opening");
  write("grasps:\n  - id: a\n    grasp_pose: {p: [0, 0, 0]}\n    grasp_posture: {opening: 0.01}\n    approach: {}\n");
  const InputError e = error();
  EXPECT_EQ(e.field(), "grasps[0].approach");
  EXPECT_NE(std::string(e.what()).find("grasps.yaml"), std::string::npos);
}

TEST_F(GraspFile, TheCliExitsWithStatus2) {
  write("grasps:\n  - id: a\n    grasp_pose: {p: [0, 0]}\n    grasp_posture: {opening: 0.01}\n");
  const std::string out = (dir_ / "out.txt").string();
  const int rc = std::system(
      (std::string(REGRIP_BINARY) + " grasps check --puzzle " + dir_.string() + " > " + out + " 2>&1").c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("grasps[0].grasp_pose.p"), std::string::npos) << text;
}

}  // namespace
}  // namespace regrip::grasps
