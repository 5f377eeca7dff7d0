// robot.yaml's `mesh_collision` key (docs/robot.md, "Mesh collision"), on the mesh twin of
// pr2_arms placed in the ring-and-card puzzle (test/data/robot/pr2_twin/ring_card*.yaml).
#include <gtest/gtest.h>

#include <fstream>

#include "fixture.hpp"
#include "regrip/core/error.hpp"
#include "regrip/grasps/setup.hpp"

namespace regrip::grasps {
namespace {

namespace fs = std::filesystem;

fs::path twin() { return fs::path(REGRIP_TEST_DATA) / "robot" / "pr2_twin"; }

int hulls(const robot::RobotModel& m) {
  int n = 0;
  for (const auto& link : m.links())
    for (const auto& p : link.collision) n += p.hull != nullptr;
  return n;
}

TEST(RobotFileMeshCollision, HullByDefaultMeshWhenAsked) {
  const auto puzzle = scene::loadPuzzle(test::repoData() / "puzzles" / "ring_card");
  EXPECT_EQ(hulls(*loadPuzzleRobot(puzzle, twin() / "ring_card.yaml").model), 21);  // every link's mesh
  EXPECT_EQ(hulls(*loadPuzzleRobot(puzzle, twin() / "ring_card_mesh.yaml").model), 0);
}

TEST(RobotFileMeshCollision, AnUnknownModeNamesTheField) {
  const auto puzzle = scene::loadPuzzle(test::repoData() / "puzzles" / "ring_card");
  const fs::path file = fs::temp_directory_path() / "regrip_robot_bad_mesh_collision.yaml";
  std::ofstream(file) << "format: regrip-robot/1\nrobot: pr2_arms\nurdf: "
                      << (twin() / "urdf" / "pr2_arms.urdf").string()
                      << "\ngroups: " << (twin() / "config" / "groups.yaml").string()
                      << "\nmesh_collision: bvh\nbase_pose: {p: [0, 0.55, -0.69], rpy: [0, 0, 0]}\n";
  try {
    (void)loadPuzzleRobot(puzzle, file);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "mesh_collision");
    EXPECT_NE(std::string(e.what()).find("'hull' or 'mesh'"), std::string::npos) << e.what();
  }
  fs::remove(file);
}

}  // namespace
}  // namespace regrip::grasps
