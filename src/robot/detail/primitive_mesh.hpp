#pragma once
// Triangle meshes of URDF primitives, for the viewer and for bounding spheres.
// Collision itself uses FCL's exact primitives; these are only pictures.
#include <cmath>

#include "regrip/geometry/mesh.hpp"

namespace regrip::robot::detail {

/// A UV sphere of radius r centred at the origin.
inline geometry::Mesh sphereMesh(double r, int rings = 8, int segments = 12) {
  geometry::Mesh m;
  m.vertices.push_back({0, 0, r});
  for (int i = 1; i < rings; ++i) {
    const double th = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * M_PI * j / segments;
      m.vertices.push_back({r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th)});
    }
  }
  m.vertices.push_back({0, 0, -r});
  const int south = int(m.vertices.size()) - 1;
  auto at = [&](int ring, int j) { return 1 + (ring - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) m.triangles.push_back({0, at(1, j), at(1, j + 1)});
  for (int i = 1; i < rings - 1; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  for (int j = 0; j < segments; ++j) m.triangles.push_back({south, at(rings - 1, j + 1), at(rings - 1, j)});
  return m;
}

/// A cylinder of radius r and length l along z, centred at the origin.
inline geometry::Mesh cylinderMesh(double r, double l, int segments = 16) {
  geometry::Mesh m;
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * M_PI * j / segments;
      m.vertices.push_back({r * std::cos(ph), r * std::sin(ph), s == 0 ? -l / 2 : l / 2});
    }
  const int bottom = int(m.vertices.size());
  m.vertices.push_back({0, 0, -l / 2});
  const int top = int(m.vertices.size());
  m.vertices.push_back({0, 0, l / 2});
  for (int j = 0; j < segments; ++j) {
    const int a = j, b = (j + 1) % segments, c = a + segments, d = b + segments;
    m.triangles.push_back({a, b, d});
    m.triangles.push_back({a, d, c});
    m.triangles.push_back({bottom, b, a});
    m.triangles.push_back({top, c, d});
  }
  return m;
}

}  // namespace regrip::robot::detail
