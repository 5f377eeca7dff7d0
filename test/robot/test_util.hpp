#pragma once
// Paths of the robot layer's test fixtures, and reading one.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace regrip::robot::test {

inline std::filesystem::path testData() { return REGRIP_TEST_DATA; }
inline std::filesystem::path repoData() { return std::filesystem::path(REGRIP_TEST_DATA) / ".." / ".." / "data"; }
inline std::filesystem::path pr2Urdf() { return repoData() / "robots" / "pr2_arms" / "pr2_arms.urdf"; }
inline std::filesystem::path pr2Groups() { return repoData() / "robots" / "pr2_arms" / "groups.yaml"; }
inline std::filesystem::path testArmPackage() { return testData() / "robot" / "ros_pkg" / "test_arm_description"; }
inline std::filesystem::path testArmUrdf() { return testArmPackage() / "urdf" / "test_arm.urdf"; }
inline std::filesystem::path testArmGroups() { return testArmPackage() / "config" / "groups.yaml"; }

/// A fixture file's text, for tests that write an edited copy.
inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace regrip::robot::test
