#include "regrip/robot/ros_packages.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace regrip::robot {

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> splitPath(const char* value) {
  std::vector<fs::path> out;
  if (!value) return out;
  std::stringstream ss(value);
  std::string item;
  while (std::getline(ss, item, ':'))
    if (!item.empty()) out.emplace_back(item);
  return out;
}

std::optional<fs::path> crawl(const fs::path& dir, const std::string& name, int depth) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return std::nullopt;
  if (isPackage(dir, name)) return dir;
  // A package holds no other packages (rospack stops there too).
  if (depth <= 0 || fs::exists(dir / "package.xml", ec)) return std::nullopt;
  std::vector<fs::path> children;
  for (const auto& e : fs::directory_iterator(dir, fs::directory_options::skip_permission_denied, ec))
    if (e.is_directory(ec) && e.path().filename().string().rfind('.', 0) != 0) children.push_back(e.path());
  std::sort(children.begin(), children.end());  // the same answer on every file system
  for (const auto& c : children)
    if (auto found = crawl(c, name, depth - 1)) return found;
  return std::nullopt;
}

}  // namespace

std::vector<fs::path> packagePathFromEnvironment() {
  std::vector<fs::path> out = splitPath(std::getenv("ROS_PACKAGE_PATH"));
  for (const auto& prefix : splitPath(std::getenv("AMENT_PREFIX_PATH"))) out.push_back(prefix / "share");
  return out;
}

std::string packageXmlName(const fs::path& package_xml) {
  std::ifstream in(package_xml);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  // Comments may mention <name> (ours do): drop them first.
  for (auto c = text.find("<!--"); c != std::string::npos; c = text.find("<!--", c)) {
    const auto end = text.find("-->", c);
    text.erase(c, end == std::string::npos ? std::string::npos : end + 3 - c);
  }
  // <name> is a direct child of <package> (REP 149); the first one is it.
  const auto open = text.find("<name>");
  if (open == std::string::npos) return {};
  const auto close = text.find("</name>", open);
  if (close == std::string::npos) return {};
  std::string name = text.substr(open + 6, close - open - 6);
  const auto first = name.find_first_not_of(" \t\r\n");
  const auto last = name.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : name.substr(first, last - first + 1);
}

bool isPackage(const fs::path& dir, const std::string& name) {
  if (dir.filename() == name) return true;
  return packageXmlName(dir / "package.xml") == name;
}

std::optional<fs::path> findPackage(const std::string& name, const std::vector<fs::path>& roots, int max_depth) {
  for (const auto& root : roots)
    if (auto found = crawl(root, name, max_depth)) return found;
  return std::nullopt;
}

}  // namespace regrip::robot
