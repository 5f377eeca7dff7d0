#include "regrip/geometry/erosion.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "regrip/core/error.hpp"
#include "regrip/geometry/ray_cast.hpp"

namespace regrip::geometry {

Mesh erodedMesh(const Mesh& mesh, double depth) {
  REGRIP_CHECK(depth >= 0 && std::isfinite(depth), "erosion depth must be finite and >= 0");
  Mesh out = mesh;
  if (depth == 0) return out;
  // The outward normals of the faces around each vertex.
  std::vector<std::vector<Eigen::Vector3d>> normals(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[tri[0]], b = mesh.vertices[tri[1]], c = mesh.vertices[tri[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-300) continue;  // degenerate triangle: no plane
    const Eigen::Vector3d u = n.normalized();
    for (int k : tri) normals[k].push_back(u);
  }
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const auto& list = normals[v];
    if (list.empty()) continue;
    // Minimise sum_i (n_i . d + depth)^2: A d = -depth sum n_i with A = sum n_i n_i^T,
    // solved on A's well-conditioned eigen-directions only (on a flat face A has
    // rank 1 and d is -depth n; at an edge rank 2; at a corner rank 3).
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (const auto& n : list) {
      A += n * n.transpose();
      rhs -= depth * n;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(A);
    const double top = eig.eigenvalues().maxCoeff();
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      const double lambda = eig.eigenvalues()[i];
      // A direction the planes barely constrain (within ~6 degrees of all of them):
      // left alone, or the tip of a needle would run far down its axis.
      if (lambda < 1e-2 * top) continue;
      const Eigen::Vector3d e = eig.eigenvectors().col(i);
      d += e * (e.dot(rhs) / lambda);
    }
    out.vertices[v] += d;
  }
  return out;
}

Shape erodedShape(const Shape& shape, double depth) {
  REGRIP_CHECK(depth >= 0 && std::isfinite(depth), "erosion depth must be finite and >= 0");
  if (shape.kind == Shape::Kind::kBox) {
    Eigen::Vector3d size = shape.box_size;
    for (int i = 0; i < 3; ++i) size[i] = std::max(size[i] - 2 * depth, 1e-3 * size[i]);
    return Shape::box(size);
  }
  REGRIP_CHECK(shape.mesh != nullptr, "mesh shape without a mesh");
  return Shape::fromMesh(erodedMesh(*shape.mesh, depth));
}

double thinnestWall(const Shape& shape, double quantile, int max_rays) {
  REGRIP_CHECK(quantile >= 0 && quantile <= 1 && max_rays > 0, "bad thinnestWall arguments");
  if (shape.kind == Shape::Kind::kBox) return shape.box_size.minCoeff();
  if (!shape.mesh || shape.mesh->triangles.empty()) return 0;
  const Mesh& mesh = *shape.mesh;
  const auto [lo, hi] = mesh.bounds();
  const double eps = 1e-9 * std::max(1.0, (hi - lo).norm());
  std::vector<std::pair<double, double>> samples;  // (distance, area)
  const std::size_t n = mesh.triangles.size();
  const std::size_t stride = std::max<std::size_t>(1, n / std::size_t(max_rays));
  for (std::size_t t = 0; t < n; t += stride) {
    const double area = triangleArea(mesh, int(t));
    if (!(area > 0)) continue;
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d c = (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
    if (const auto hit = castRay(mesh, c, -triangleNormal(mesh, int(t)), eps)) samples.push_back({hit->t, area});
  }
  if (samples.empty()) return 0;
  std::sort(samples.begin(), samples.end());
  double total = 0;
  for (const auto& s : samples) total += s.second;
  double acc = 0;
  for (const auto& s : samples) {
    acc += s.second;
    if (acc >= quantile * total) return s.first;
  }
  return samples.back().first;
}

}  // namespace regrip::geometry
