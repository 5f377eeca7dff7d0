#pragma once
// Triangle meshes of URDF primitives, for the viewer and for bounding spheres.
// Collision itself uses FCL's exact primitives; these are only pictures.
#include <cmath>

#include "regrip/geometry/mesh.hpp"
#include "regrip/geometry/tessellate.hpp"

namespace regrip::robot::detail {

/// A UV sphere of radius r centred at the origin.
inline geometry::Mesh sphereMesh(double r, int rings = 8, int segments = 12) {
  return geometry::uvSphere(r, rings, segments);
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
