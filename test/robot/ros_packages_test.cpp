// Finding ROS packages for package:// URIs (robot/ros_packages.hpp): by the
// package.xml <name> as well as by folder name, through ROS_PACKAGE_PATH and
// AMENT_PREFIX_PATH, with an error that says where it looked.
#include "regrip/robot/ros_packages.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "regrip/core/error.hpp"
#include "regrip/robot/model.hpp"
#include "test_util.hpp"

namespace regrip::robot {
namespace {

namespace fs = std::filesystem;

fs::path workspace() { return test::testData() / "robot" / "ros_ws"; }
fs::path tetraUrdf() { return workspace() / "tetra.urdf"; }

/// Sets (or, for nullptr, unsets) an environment variable for one test's scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    value ? setenv(name, value, 1) : unsetenv(name);
  }
  ~ScopedEnv() { had_ ? setenv(name_.c_str(), old_.c_str(), 1) : unsetenv(name_.c_str()); }

 private:
  std::string name_, old_;
  bool had_ = false;
};

TEST(RosPackages, APackageIsKnownByItsPackageXmlNameAndByItsFolder) {
  const fs::path pkg = workspace() / "src" / "tetra_folder";
  EXPECT_EQ(packageXmlName(pkg / "package.xml"), "tetra_description");
  EXPECT_TRUE(isPackage(pkg, "tetra_description"));
  EXPECT_TRUE(isPackage(pkg, "tetra_folder"));
  EXPECT_FALSE(isPackage(pkg, "test_arm_description"));
  // Found two levels below a root (the workspace), by either name; not by another.
  EXPECT_EQ(findPackage("tetra_description", {workspace()}), pkg);
  EXPECT_EQ(findPackage("tetra_folder", {workspace()}), pkg);
  EXPECT_FALSE(findPackage("tetra_description", {workspace()}, 1).has_value());  // depth 1 stops at src/
  EXPECT_FALSE(findPackage("no_such_package", {workspace(), test::testData()}).has_value());
}

TEST(RosPackages, EnvironmentPathsAreReadInOrderWithAmentShare) {
  ScopedEnv ros("ROS_PACKAGE_PATH", "/a/src::/b");
  ScopedEnv ament("AMENT_PREFIX_PATH", "/opt/ros/humble:/ws/install");
  const auto dirs = packagePathFromEnvironment();
  ASSERT_EQ(dirs.size(), 4u);  // the empty entry is skipped
  EXPECT_EQ(dirs[0], fs::path("/a/src"));
  EXPECT_EQ(dirs[1], fs::path("/b"));
  EXPECT_EQ(dirs[2], fs::path("/opt/ros/humble/share"));
  EXPECT_EQ(dirs[3], fs::path("/ws/install/share"));
}

TEST(RosPackages, AUrdfOutsideItsPackageLoadsThroughRosPackagePath) {
  ScopedEnv ament("AMENT_PREFIX_PATH", nullptr);
  {
    ScopedEnv ros("ROS_PACKAGE_PATH", (workspace() / "src").c_str());
    const auto m = RobotModel::load(tetraUrdf());
    const Link& base = m->links()[m->linkIndex("base")];
    ASSERT_EQ(base.collision.size(), 1u);
    EXPECT_EQ(base.collision[0].mesh->triangleCount(), 4u);               // the tetrahedron: 4 faces
    EXPECT_NEAR(base.collision[0].mesh->bounds().second.x(), 0.1, 1e-6);  // STL stores floats
  }
  {
    // The same through AMENT_PREFIX_PATH: <prefix>/share holds the packages.
    ScopedEnv ros("ROS_PACKAGE_PATH", nullptr);
    const fs::path prefix = fs::temp_directory_path() / ("regrip_ament_" + std::to_string(getpid()));
    fs::remove_all(prefix);
    fs::create_directories(prefix);
    fs::create_directory_symlink(fs::absolute(workspace() / "src"), prefix / "share");
    ScopedEnv ament2("AMENT_PREFIX_PATH", prefix.c_str());
    EXPECT_EQ(RobotModel::load(tetraUrdf())->links().size(), 1u);
    fs::remove_all(prefix);
  }
}

TEST(RosPackages, ANotFoundPackageNamesWhereItLooked) {
  ScopedEnv ament("AMENT_PREFIX_PATH", nullptr);
  ScopedEnv ros("ROS_PACKAGE_PATH", "/nowhere/one:/nowhere/two");
  try {
    (void)RobotModel::load(tetraUrdf());
    FAIL() << "the package is on no search path";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "link 'base'.collision.mesh.filename");
    const std::string msg = e.message();
    EXPECT_NE(msg.find("tetra_description"), std::string::npos) << msg;
    EXPECT_NE(msg.find("/nowhere/one"), std::string::npos) << msg;
    EXPECT_NE(msg.find("/nowhere/two"), std::string::npos) << msg;
    EXPECT_NE(msg.find("ROS_PACKAGE_PATH"), std::string::npos) << msg;
  }
  // Switched off, the environment is not searched even when it would find it.
  ScopedEnv found("ROS_PACKAGE_PATH", (workspace() / "src").c_str());
  LoadOptions no_env;
  no_env.use_environment = false;
  EXPECT_THROW((void)RobotModel::load(tetraUrdf(), {}, no_env), InputError);
}

}  // namespace
}  // namespace regrip::robot
