#pragma once
// Finding ROS packages for package:// URIs the way ROS tools do (docs/robot.md,
// "ROS packages"): a package is a directory with a package.xml, known by the
// <name> in that file -- which is often not its folder's name in a workspace --
// or, for a directory without one, by its folder's name. Search roots come from
// the robot file (package_path), ROS_PACKAGE_PATH and AMENT_PREFIX_PATH; each
// root is searched downwards as rospack crawls: into subdirectories, not into a
// package once found, not into hidden directories.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace regrip::robot {

/// ROS_PACKAGE_PATH's entries (':'-separated), then <prefix>/share for each entry
/// of AMENT_PREFIX_PATH (ROS 2 installs packages there); empty entries skipped.
std::vector<std::filesystem::path> packagePathFromEnvironment();

/// The <name> of a package.xml file; empty when the file is missing or has none.
std::string packageXmlName(const std::filesystem::path& package_xml);

/// Whether `dir` is package `name`: its package.xml names it so, or it has no
/// package.xml and its folder is called `name`, or its folder is called `name`.
bool isPackage(const std::filesystem::path& dir, const std::string& name);

/// The directory of package `name` under the first root that holds it (a root
/// may itself be the package), searching at most `max_depth` levels below each
/// root; nullopt when none does.
std::optional<std::filesystem::path> findPackage(const std::string& name,
                                                 const std::vector<std::filesystem::path>& roots, int max_depth = 6);

}  // namespace regrip::robot
