#include "regrip/geometry/mesh_io.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <bit>
#include <cstring>
#include <fstream>

#include "regrip/core/error.hpp"

namespace regrip::geometry {

namespace {

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, double scale, Mesh& out) {
  const aiMatrix4x4 X = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* am = scene->mMeshes[node->mMeshes[k]];
    const int base = int(out.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D p = X * am->mVertices[v];
      out.vertices.emplace_back(scale * p.x, scale * p.y, scale * p.z);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no volume
      out.triangles.push_back(
          {base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], X, scale, out);
}

}  // namespace

Mesh loadMesh(const std::filesystem::path& file, double scale) {
  if (!std::filesystem::exists(file)) throw InputError(file.string(), "", "mesh file not found");
  if (!(scale > 0) || !std::isfinite(scale)) throw InputError(file.string(), "scale", "must be a positive number");
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw InputError(file.string(), "", std::string("cannot read mesh: ") + importer.GetErrorString());
  Mesh m;
  collect(scene, scene->mRootNode, aiMatrix4x4(), scale, m);
  if (m.triangles.empty()) throw InputError(file.string(), "", "mesh file holds no triangles");
  for (const auto& v : m.vertices)
    if (!v.allFinite()) throw InputError(file.string(), "", "mesh has a non-finite vertex");
  return m;
}

void writeObj(const std::filesystem::path& file, const Mesh& mesh, const std::string& object_name) {
  writeObj(file, std::vector<std::pair<std::string, Mesh>>{{object_name, mesh}});
}

void writeObj(const std::filesystem::path& file, const std::vector<std::pair<std::string, Mesh>>& objects) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out.precision(9);
    out << "# written by regrip\n";
    int base = 1;
    for (const auto& [name, mesh] : objects) {
      if (!name.empty()) out << "o " << name << "\n";
      for (const auto& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
      for (const auto& t : mesh.triangles)
        out << "f " << t[0] + base << ' ' << t[1] + base << ' ' << t[2] + base << '\n';
      base += int(mesh.vertices.size());
    }
    if (!out) throw std::runtime_error("error writing " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

void writeStl(const std::filesystem::path& file, const Mesh& mesh, const std::string& header) {
  static_assert(std::endian::native == std::endian::little, "binary STL is little-endian");
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    char head[80] = {};
    std::memcpy(head, header.data(), std::min<std::size_t>(header.size(), sizeof head));
    out.write(head, sizeof head);
    const std::uint32_t count = std::uint32_t(mesh.triangles.size());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
      const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
      float record[12];
      for (int k = 0; k < 3; ++k) {
        record[k] = float(n[k]);
        record[3 + k] = float(a[k]);
        record[6 + k] = float(b[k]);
        record[9 + k] = float(c[k]);
      }
      out.write(reinterpret_cast<const char*>(record), sizeof record);
      const std::uint16_t attributes = 0;
      out.write(reinterpret_cast<const char*>(&attributes), 2);
    }
    if (!out) throw std::runtime_error("error writing " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace regrip::geometry
