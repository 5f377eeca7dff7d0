#pragma once
// Mesh files through assimp (STL, OBJ, DAE, PLY, ...), and OBJ and STL output.
#include <filesystem>

#include "regrip/geometry/mesh.hpp"

namespace regrip::geometry {

/// Reads every mesh in the file, merged, with node transforms applied and
/// vertices scaled by `scale` (e.g. 0.001 for millimetre files).
/// @throws InputError when the file is missing, unreadable or holds no triangles.
Mesh loadMesh(const std::filesystem::path& file, double scale = 1.0);

/// Writes a Wavefront OBJ file atomically (temporary file + rename).
/// @throws std::runtime_error when the file cannot be written.
void writeObj(const std::filesystem::path& file, const Mesh& mesh, const std::string& object_name = "");

/// Writes several named meshes (already in a common frame) as objects of one OBJ file.
void writeObj(const std::filesystem::path& file, const std::vector<std::pair<std::string, Mesh>>& objects);

/// Writes a binary STL file atomically: the 80-byte header (`header`, cut to 80 characters),
/// the triangle count, and per triangle its unit normal and three vertices as 32-bit floats
/// (little-endian), in the mesh's units (STL has none; URDF reads metres).
/// @throws std::runtime_error when the file cannot be written.
void writeStl(const std::filesystem::path& file, const Mesh& mesh, const std::string& header = "regrip");

}  // namespace regrip::geometry
