#pragma once
// The bundled puzzle and its robot, loaded once per test binary (loading derives
// the allowed-collision list, which samples the robot: worth doing once).
#include <filesystem>

#include "regrip/grasps/feasibility.hpp"
#include "regrip/grasps/setup.hpp"
#include "regrip/roadmap/graph.hpp"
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

/// The object where `grasp`'s tool faces the card 15 cm in front of it (tool x =
/// world -y, tool y = world z), and a roadmap around it: vertex 0 there, an edge
/// through the card (to 1), two free ones of 5 and 4 cm (to 2, 3), an edge 2-3,
/// and an isolated vertex 4.
struct FrontOfCard {
  Configuration X0;
  roadmap::Graph graph{Metric(0.05)};
  Configuration moved(const Eigen::Vector3d& d) const { return Configuration(X0.p + d, X0.q); }
  explicit FrontOfCard(const Grasp& grasp) {
    Eigen::Matrix3d R;
    R.col(0) = Eigen::Vector3d(0, -1, 0);
    R.col(1) = Eigen::Vector3d(0, 0, 1);
    R.col(2) = R.col(0).cross(R.col(1));
    X0 = Configuration(Eigen::Vector3d(0, 0.15, 0), Eigen::Quaterniond(R)) * grasp.grasp_pose.inverse();
    graph.addVertex(X0);
    graph.addVertex(moved({0, -0.2, 0}));  // through the card
    graph.addVertex(moved({0.05, 0, 0}));
    graph.addVertex(moved({0, 0, 0.04}));
    graph.addVertex(moved({0.3, 0.3, 0.3}));  // isolated
    graph.addEdge(0, 1);
    graph.addEdge(0, 2);
    graph.addEdge(0, 3);
    graph.addEdge(2, 3);
  }
};

}  // namespace regrip::grasps::test
