#pragma once
// A robot's mesh twin: every link's collision primitives (boxes, spheres, cylinders) written
// out as one binary STL per link at a chosen density, and a copy of the URDF whose
// <collision> elements name those meshes. Same links, link frames and joints, so the twin and
// the original can be checked against each other (docs/robot.md, "Mesh collision"; the
// bundled twin test/data/robot/pr2_twin/ is made by `regrip robot export-meshes`).
#include <filesystem>
#include <string>
#include <vector>

#include "regrip/geometry/tessellate.hpp"

namespace regrip::robot {

struct MeshTwinParams {
  /// How the primitives are tessellated; the default (circumscribed, 0.2 mm chord tolerance,
  /// 3 cm edges on flat faces) gives pr2_arms about 30,000 triangles.
  geometry::TessellationParams tessellation;
  /// Meshes are named package://<package>/meshes/<link>.stl; empty: relative to the URDF,
  /// ../meshes/<link>.stl. The output directory is laid out as a ROS package either way.
  std::string package;
  /// The groups file copied to config/groups.yaml (the twin has the same arms); none if empty.
  std::filesystem::path groups;
};

struct MeshTwinResult {
  struct LinkMesh {
    std::string link;
    std::filesystem::path file;
    std::size_t triangles = 0;
  };
  std::filesystem::path urdf;  ///< <out>/urdf/<robot>.urdf
  std::vector<LinkMesh> meshes;
  std::size_t triangles = 0;  ///< in all meshes
};

/// Writes the mesh twin of `urdf` under `out_dir`: urdf/<robot>.urdf, meshes/<link>.stl (one
/// per link with collision geometry, its elements merged in the link frame; a mesh element is
/// copied as it is), config/groups.yaml. The URDF text is kept except its <collision>
/// elements, replaced by one per link naming its mesh (origin at the link frame).
/// @throws InputError for a URDF that does not load (RobotModel::load's errors).
MeshTwinResult writeMeshTwin(const std::filesystem::path& urdf, const std::filesystem::path& out_dir,
                             const MeshTwinParams& params = {});

}  // namespace regrip::robot
