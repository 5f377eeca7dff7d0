// The default store's name (manipulation::defaultStorePath; docs/solve.md,
// "Stores"): one store per robot file, the puzzle's own robot.yaml keeping the
// name stores had before --robot existed.
#include <gtest/gtest.h>

#include <cstdlib>

#include "regrip/manipulation/store_setup.hpp"

namespace regrip::manipulation {
namespace {

namespace fs = std::filesystem;

class DefaultStorePath : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* x = std::getenv("XDG_CACHE_HOME");
    if (x) saved_ = x;
    had_ = x != nullptr;
    setenv("XDG_CACHE_HOME", "/tmp/regrip_store_path_test", 1);
  }
  void TearDown() override {
    if (had_)
      setenv("XDG_CACHE_HOME", saved_.c_str(), 1);
    else
      unsetenv("XDG_CACHE_HOME");
  }
  const scene::Puzzle puzzle_ = scene::loadPuzzle(scene::bundledPuzzleDir());
  std::string saved_;
  bool had_ = false;
};

TEST_F(DefaultStorePath, ThePuzzlesOwnRobotKeepsTheOldName) {
  // The name before robot files could be chosen: <scene>-<geometry hash>.db.
  const fs::path old = fs::path("/tmp/regrip_store_path_test/regrip") /
                       (puzzle_.scene.name + "-" + puzzle_.scene.geometryHash() + ".db");
  EXPECT_EQ(defaultStorePath(puzzle_), old);
  EXPECT_EQ(defaultStorePath(puzzle_, puzzle_.dir / "robot.yaml"), old);
  // The same file under another spelling.
  EXPECT_EQ(defaultStorePath(puzzle_, puzzle_.dir / ".." / puzzle_.dir.filename() / "robot.yaml"), old);
}

TEST_F(DefaultStorePath, AnotherRobotFileHasItsOwnStore) {
  const fs::path old = defaultStorePath(puzzle_);
  const fs::path far = defaultStorePath(puzzle_, puzzle_.dir / "robot_far.yaml");
  EXPECT_NE(far, old);
  EXPECT_EQ(far.parent_path(), old.parent_path());
  const std::string name = far.filename().string();
  EXPECT_EQ(name.rfind(old.stem().string() + "-robot_far-", 0), 0u) << name;  // readable: scene, hash, file
  EXPECT_EQ(far.extension(), ".db");
  // Two files of one name in different directories: two stores.
  EXPECT_NE(defaultStorePath(puzzle_, "/tmp/a/robot_far.yaml"), defaultStorePath(puzzle_, "/tmp/b/robot_far.yaml"));
  // Stable: the same file, the same store.
  EXPECT_EQ(defaultStorePath(puzzle_, puzzle_.dir / "robot_far.yaml"), far);
}

}  // namespace
}  // namespace regrip::manipulation
