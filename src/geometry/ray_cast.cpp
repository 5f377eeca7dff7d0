#include "regrip/geometry/ray_cast.hpp"

#include <array>
#include <cmath>

namespace regrip::geometry {

namespace {

/// Moller-Trumbore: t of the hit of origin + t d with triangle (a, b, c), or NaN.
double rayTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d pv = d.cross(e2);
  const double det = e1.dot(pv);
  // Parallel to the plane (relative to the edge lengths): no single crossing.
  if (std::abs(det) < 1e-14 * e1.norm() * e2.norm()) return std::nan("");
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(pv) * inv;
  if (u < 0 || u > 1) return std::nan("");
  const Eigen::Vector3d qv = s.cross(e1);
  const double v = d.dot(qv) * inv;
  if (v < 0 || u + v > 1) return std::nan("");
  return e2.dot(qv) * inv;
}

int crossings(const Mesh& mesh, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  int n = 0;
  for (const auto& t : mesh.triangles) {
    const double s = rayTriangle(o, d, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    n += s > 0;
  }
  return n;
}

}  // namespace

std::optional<RayHit> castRay(const Mesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                              double t_min) {
  const Eigen::Vector3d d = direction.normalized();
  std::optional<RayHit> best;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const double s = rayTriangle(origin, d, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    if (!(s > t_min) || (best && s >= best->t)) continue;
    best = RayHit{s, int(i), Eigen::Vector3d::Zero()};
  }
  if (best) best->normal = triangleNormal(mesh, best->triangle);
  return best;
}

bool containsPoint(const Mesh& mesh, const Eigen::Vector3d& p) {
  // Skew directions: no axis, no simple diagonal, so that grid-aligned meshes are
  // rarely hit at an edge.
  static const std::array<Eigen::Vector3d, 3> kDirs{Eigen::Vector3d(0.5773, 0.5897, 0.5648).normalized(),
                                                    Eigen::Vector3d(-0.6931, 0.1213, 0.7105).normalized(),
                                                    Eigen::Vector3d(0.2281, -0.8923, 0.3895).normalized()};
  int odd = 0;
  for (const auto& d : kDirs) odd += crossings(mesh, p, d) % 2;
  return odd >= 2;
}

Eigen::Vector3d triangleNormal(const Mesh& mesh, int i) {
  const auto& t = mesh.triangles[i];
  const Eigen::Vector3d& a = mesh.vertices[t[0]];
  return (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).normalized();
}

double triangleArea(const Mesh& mesh, int i) {
  const auto& t = mesh.triangles[i];
  const Eigen::Vector3d& a = mesh.vertices[t[0]];
  return 0.5 * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
}

}  // namespace regrip::geometry
