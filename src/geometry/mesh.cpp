#include "regrip/geometry/mesh.hpp"

#include <map>

#include "regrip/geometry/shapes.hpp"

namespace regrip::geometry {

std::pair<Eigen::Vector3d, Eigen::Vector3d> Mesh::bounds() const {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

double Mesh::volume() const {
  double v6 = 0.0;
  for (const auto& t : triangles) v6 += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]]));
  return v6 / 6.0;
}

bool Mesh::isWatertight() const {
  // Each directed edge must appear once, and its reverse once.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, n] : directed) {
    if (n != 1) return false;
    auto it = directed.find({e.second, e.first});
    if (it == directed.end() || it->second != 1) return false;
  }
  return !triangles.empty();
}

void Mesh::append(const Mesh& other, const Configuration& X) {
  const int base = int(vertices.size());
  for (const auto& v : other.vertices) vertices.push_back(X * v);
  for (const auto& t : other.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

Mesh Mesh::transformed(const Configuration& X) const {
  Mesh m;
  m.append(*this, X);
  return m;
}

Shape Shape::box(const Eigen::Vector3d& size) {
  Shape s;
  s.kind = Kind::kBox;
  s.box_size = size;
  s.mesh = std::make_shared<const Mesh>(boxMesh(size));
  return s;
}

Shape Shape::fromMesh(Mesh mesh) {
  Shape s;
  s.kind = Kind::kMesh;
  s.mesh = std::make_shared<const Mesh>(std::move(mesh));
  return s;
}

}  // namespace regrip::geometry
