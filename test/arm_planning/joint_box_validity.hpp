#pragma once
// A mock of the caller's validity for the arm planner's tests: forbidden boxes in
// the coordinates of two joints of the full robot joint vector. Nothing else is in
// collision, so every expected result follows from the boxes by hand.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "regrip/arm_planning/joint_motion.hpp"
#include "regrip/robot/model.hpp"

namespace regrip::arm_planning::test {

struct JointBox {
  double lo_a, hi_a;  ///< range of the first joint, closed
  double lo_b, hi_b;  ///< range of the second joint, closed
};

struct ForbiddenBoxes {
  int a = 0, b = 1;  ///< full joint-vector indices of the two joints
  std::vector<JointBox> boxes;
  long calls = 0;

  bool valid(const Eigen::VectorXd& q) const {
    for (const JointBox& box : boxes)
      if (q[a] >= box.lo_a && q[a] <= box.hi_a && q[b] >= box.lo_b && q[b] <= box.hi_b) return false;
    return true;
  }
  /// A callback for the planner; counts its calls in `calls`.
  RobotStateValidity callback() {
    return [this](const Eigen::VectorXd& q) {
      ++calls;
      return valid(q);
    };
  }
};

inline std::filesystem::path repoData() { return std::filesystem::path(REGRIP_TEST_DATA) / ".." / ".." / "data"; }

/// ompl::RNG::setSeed without its "random number generation already started" error:
/// OMPL 1.5 re-seeds its seed generator anyway, so what follows is reproducible.
inline void seedOmpl(std::uint32_t seed) {
  const auto level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
  ompl::msg::setLogLevel(level);
}

/// The bundled two-arm PR2, loaded once for the whole binary.
inline const robot::RobotModel& pr2() {
  static const std::shared_ptr<const robot::RobotModel> model = robot::RobotModel::load(
      repoData() / "robots" / "pr2_arms" / "pr2_arms.urdf", repoData() / "robots" / "pr2_arms" / "groups.yaml");
  return *model;
}

}  // namespace regrip::arm_planning::test
