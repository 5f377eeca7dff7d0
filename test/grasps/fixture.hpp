#pragma once
// The bundled puzzle and its robot, loaded once per test binary (loading derives
// the allowed-collision list, which samples the robot: worth doing once).
#include <filesystem>

#include "regrip/grasps/feasibility.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::grasps::test {

inline std::filesystem::path repoData() { return std::filesystem::path(REGRIP_TEST_DATA) / ".." / ".." / "data"; }

struct Bundled {
  scene::Puzzle puzzle;
  PuzzleRobot robot;
  static const Bundled& get() {
    static const Bundled b = [] {
      Bundled x{scene::loadPuzzle(repoData() / "puzzles" / "ring_card"), {}};
      x.robot = loadPuzzleRobot(x.puzzle);
      return x;
    }();
    return b;
  }
};

/// The grasp set reduced to the grasps with the given ids (in that order).
inline GraspSet subset(const GraspSet& set, const std::vector<std::string>& ids) {
  GraspSet s = set;
  s.grasps.clear();
  for (const auto& id : ids)
    for (const auto& g : set.grasps)
      if (g.id == id) s.grasps.push_back(g);
  return s;
}

}  // namespace regrip::grasps::test
