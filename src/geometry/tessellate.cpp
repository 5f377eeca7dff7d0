#include "regrip/geometry/tessellate.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include "regrip/core/error.hpp"

namespace regrip::geometry {

namespace {

constexpr double kPi = std::numbers::pi;
// The circumscribed fit stands out by this much more (relative), so that the fit survives the
// rounding of an STL file's 32-bit floats (relative 6e-8).
constexpr double kFloatMargin = 1e-6;

int divisions(double length, double max_edge) { return std::max(1, int(std::ceil(length / max_edge - 1e-9))); }

// Welds vertices with bit-identical coordinates (grids of neighbouring faces compute their
// shared edge with the same expressions), so the result is watertight.
class Welder {
 public:
  explicit Welder(Mesh& m) : m_(m) {}
  int add(const Eigen::Vector3d& v) {
    const auto key = std::make_tuple(v.x(), v.y(), v.z());
    const auto [it, inserted] = index_.emplace(key, int(m_.vertices.size()));
    if (inserted) m_.vertices.push_back(v);
    return it->second;
  }

 private:
  Mesh& m_;
  std::map<std::tuple<double, double, double>, int> index_;
};

// The plane distance from the origin of triangle t, for a mesh around the origin.
double planeDistance(const Mesh& m, const std::array<int, 3>& t) {
  const Eigen::Vector3d& a = m.vertices[t[0]];
  const Eigen::Vector3d n = (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a);
  return std::abs(n.normalized().dot(a));
}

}  // namespace

void TessellationParams::validate() const {
  REGRIP_CHECK(chord_tolerance > 0 && std::isfinite(chord_tolerance), "chord_tolerance must be positive");
  REGRIP_CHECK(max_edge > 0 && std::isfinite(max_edge), "max_edge must be positive");
  REGRIP_CHECK(min_segments >= 3, "min_segments must be at least 3");
}

int segmentsForTolerance(double radius, const TessellationParams& params) {
  params.validate();
  REGRIP_CHECK(radius > 0, "radius must be positive");
  if (params.chord_tolerance >= radius) return params.min_segments;
  // r (1 - cos(pi / n)) <= tol  <=>  n >= pi / acos(1 - tol / r).
  const int n = int(std::ceil(kPi / std::acos(1 - params.chord_tolerance / radius) - 1e-9));
  return std::max(n, params.min_segments);
}

Mesh tessellatedBox(const Eigen::Vector3d& size, const TessellationParams& params) {
  params.validate();
  REGRIP_CHECK((size.array() > 0).all(), "box sides must be positive");
  Mesh m;
  Welder weld(m);
  const Eigen::Vector3d h = size / 2;
  const std::array<int, 3> n = {divisions(size.x(), params.max_edge), divisions(size.y(), params.max_edge),
                                divisions(size.z(), params.max_edge)};
  auto coord = [&](int axis, int i) { return i == n[axis] ? h[axis] : -h[axis] + size[axis] * i / n[axis]; };
  // Face on axis `a` at side s (-1, +1), spanned by axes u, v with u x v = a (right-handed),
  // so that (u, v) order is counter-clockwise seen from outside on the + side.
  for (int a = 0; a < 3; ++a) {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    for (int s : {-1, 1}) {
      std::vector<int> grid((n[u] + 1) * (n[v] + 1));
      for (int i = 0; i <= n[u]; ++i)
        for (int j = 0; j <= n[v]; ++j) {
          Eigen::Vector3d p;
          p[a] = s * h[a];
          p[u] = coord(u, i);
          p[v] = coord(v, j);
          grid[i * (n[v] + 1) + j] = weld.add(p);
        }
      auto at = [&](int i, int j) { return grid[i * (n[v] + 1) + j]; };
      for (int i = 0; i < n[u]; ++i)
        for (int j = 0; j < n[v]; ++j) {
          const int p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1), p01 = at(i, j + 1);
          if (s > 0) {
            m.triangles.push_back({p00, p10, p11});
            m.triangles.push_back({p00, p11, p01});
          } else {
            m.triangles.push_back({p00, p11, p10});
            m.triangles.push_back({p00, p01, p11});
          }
        }
    }
  }
  return m;
}

Mesh uvSphere(double radius, int rings, int segments) {
  REGRIP_CHECK(radius > 0 && rings >= 2 && segments >= 3, "a UV sphere needs r > 0, 2 rings, 3 segments");
  Mesh m;
  m.vertices.push_back({0, 0, radius});
  for (int i = 1; i < rings; ++i) {
    const double th = kPi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * kPi * j / segments;
      m.vertices.push_back(
          {radius * std::sin(th) * std::cos(ph), radius * std::sin(th) * std::sin(ph), radius * std::cos(th)});
    }
  }
  m.vertices.push_back({0, 0, -radius});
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

Mesh tessellatedSphere(double radius, const TessellationParams& params) {
  const int segments = segmentsForTolerance(radius, params);
  const int rings = std::max(2, (segments + 1) / 2);  // latitude bands pole to pole
  Mesh m = uvSphere(radius, rings, segments);
  if (params.fit == Fit::kCircumscribed) {
    // The polyhedron is convex around the centre: scaling it by r / (its nearest face plane)
    // puts every face plane at distance >= r, so it contains the ball.
    double nearest = radius;
    for (const auto& t : m.triangles) nearest = std::min(nearest, planeDistance(m, t));
    const double s = radius / nearest * (1 + kFloatMargin);
    for (auto& v : m.vertices) v *= s;
  }
  return m;
}

Mesh tessellatedCylinder(double radius, double length, const TessellationParams& params) {
  const int segments = segmentsForTolerance(radius, params);
  REGRIP_CHECK(length > 0, "cylinder length must be positive");
  const double R = params.fit == Fit::kCircumscribed ? radius / std::cos(kPi / segments) * (1 + kFloatMargin) : radius;
  const int along = divisions(length, params.max_edge);
  const int cap_rings = divisions(R, params.max_edge);
  Mesh m;
  // Side: (along + 1) rings of `segments` vertices, bottom to top.
  for (int k = 0; k <= along; ++k) {
    const double z = k == along ? length / 2 : -length / 2 + length * k / along;
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * kPi * j / segments;
      m.vertices.push_back({R * std::cos(ph), R * std::sin(ph), z});
    }
  }
  auto side = [&](int k, int j) { return k * segments + (j % segments); };
  for (int k = 0; k < along; ++k)
    for (int j = 0; j < segments; ++j) {
      m.triangles.push_back({side(k, j), side(k, j + 1), side(k + 1, j + 1)});
      m.triangles.push_back({side(k, j), side(k + 1, j + 1), side(k + 1, j)});
    }
  // Caps: concentric rings from the rim (shared with the side) inwards, and a centre vertex.
  for (int top = 0; top < 2; ++top) {
    const double z = top ? length / 2 : -length / 2;
    std::vector<int> outer(segments);
    for (int j = 0; j < segments; ++j) outer[j] = side(top ? along : 0, j);
    for (int r = cap_rings - 1; r >= 1; --r) {
      std::vector<int> inner(segments);
      const double rr = R * r / cap_rings;
      for (int j = 0; j < segments; ++j) {
        const double ph = 2 * kPi * j / segments;
        inner[j] = int(m.vertices.size());
        m.vertices.push_back({rr * std::cos(ph), rr * std::sin(ph), z});
      }
      for (int j = 0; j < segments; ++j) {
        const int a = outer[j], b = outer[(j + 1) % segments], c = inner[(j + 1) % segments], d = inner[j];
        if (top) {
          m.triangles.push_back({a, b, c});
          m.triangles.push_back({a, c, d});
        } else {
          m.triangles.push_back({a, c, b});
          m.triangles.push_back({a, d, c});
        }
      }
      outer = inner;
    }
    const int centre = int(m.vertices.size());
    m.vertices.push_back({0, 0, z});
    for (int j = 0; j < segments; ++j) {
      const int a = outer[j], b = outer[(j + 1) % segments];
      if (top)
        m.triangles.push_back({centre, a, b});
      else
        m.triangles.push_back({centre, b, a});
    }
  }
  return m;
}

}  // namespace regrip::geometry
