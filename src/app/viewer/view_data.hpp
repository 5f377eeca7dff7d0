#pragma once
// The data of the viewer page, format regrip-view/1 (docs/viewer.md): the scene's
// meshes (the collision checker's own), the problem's start and goal, the roadmap
// from a store and an object path from `regrip plan object --json`, as one JSON
// object the page reads.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "regrip/core/configuration.hpp"
#include "regrip/core/metric.hpp"
#include "regrip/scene/scene.hpp"

namespace regrip::app::viewer {

inline constexpr const char* kFormat = "regrip-view/1";

/// Playback speed of an object path on the page's timeline [metric units per
/// second]: waypoint i is reached at (metric length up to i) / kPathSpeed.
inline constexpr double kPathSpeed = 0.05;

/// An object path as `regrip plan object --json` writes it.
struct ObjectPath {
  std::filesystem::path file;
  std::string status;   ///< "" when the file has none
  std::string problem;  ///< "" when the file has none
  std::vector<Configuration> waypoints;
};

/// Reads the `path` of a `regrip plan object --json` file (other fields are
/// optional: `status`, `problem`).
/// @throws InputError naming the file and the field (e.g. "path[3].q") when the file
/// is missing, is not JSON, or a waypoint is malformed (not 3 + 4 finite numbers, a
/// quaternion far from unit norm).
ObjectPath readObjectPath(const std::filesystem::path& file);

struct ViewInputs {
  scene::Puzzle puzzle;
  std::optional<std::string> problem;          ///< problem name
  std::optional<std::filesystem::path> store;  ///< roadmap store
  std::optional<ObjectPath> path;
};

/// Builds the page data. @throws InputError for an unknown problem or a store that
/// is missing, not a store, or built for another scene.
nlohmann::json buildViewData(const ViewInputs& in);

}  // namespace regrip::app::viewer
