#pragma once
// Object paths in JSON (docs/formats.md, "Object path"): a list of object poses
// {p: [x, y, z], q: [w, x, y, z]} in the fixed object's frame, as `regrip plan
// object --json` writes them under `path` and `regrip view --path` reads them.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "regrip/core/configuration.hpp"

namespace regrip::plan {

/// One pose as {p: [x, y, z], q: [w, x, y, z]}.
nlohmann::json poseToJson(const Configuration& X);
/// @throws InputError(file, field) unless `j` is {p: 3 finite numbers, q: 4 finite
/// numbers of unit norm within 1e-3}; q is normalized.
Configuration poseFromJson(const nlohmann::json& j, const std::string& file, const std::string& field);

/// The list of poses.
nlohmann::json toJson(const std::vector<Configuration>& path);
/// @throws InputError(file, field + "[i]...") unless `j` is a non-empty list of poses.
std::vector<Configuration> objectPathFromJson(const nlohmann::json& j, const std::string& file,
                                              const std::string& field = "path");

/// A `regrip plan object --json` file: its `path` and the optional `status` and `problem`.
struct ObjectPathFile {
  std::string status;   ///< "" when the file has none
  std::string problem;  ///< "" when the file has none
  std::vector<Configuration> path;
};

/// @throws InputError naming the file and the field (e.g. "path[3].q") when the file
/// is missing, is not JSON, has no `path`, or a waypoint is malformed.
ObjectPathFile readObjectPathFile(const std::filesystem::path& file);

}  // namespace regrip::plan
