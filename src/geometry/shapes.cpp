#include "regrip/geometry/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "regrip/core/error.hpp"

namespace regrip::geometry {

namespace {

constexpr double kPi = std::numbers::pi;

/// Adds the quad a-b-c-d (counter-clockwise seen from outside) as two triangles.
void addQuad(Mesh& m, int a, int b, int c, int d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}

}  // namespace

Mesh boxMesh(const Eigen::Vector3d& size) {
  Mesh m;
  const Eigen::Vector3d h = size / 2.0;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  // Faces as quads, counter-clockwise seen from outside.
  addQuad(m, 0, 2, 3, 1);  // -z
  addQuad(m, 4, 5, 7, 6);  // +z
  addQuad(m, 0, 1, 5, 4);  // -y
  addQuad(m, 2, 6, 7, 3);  // +y
  addQuad(m, 0, 4, 6, 2);  // -x
  addQuad(m, 1, 3, 7, 5);  // +x
  return m;
}

double gapAngleForWidth(double major_radius, double minor_radius, double gap_width) {
  const double inner = major_radius - minor_radius;
  REGRIP_CHECK(inner > 0 && gap_width > 0 && gap_width < 2 * inner, "gap width must fit the ring");
  return 2.0 * std::asin(gap_width / (2.0 * inner));
}

Mesh torusArc(const TorusArcParams& P) {
  REGRIP_CHECK(P.major_radius > P.minor_radius && P.minor_radius > 0, "torus radii");
  REGRIP_CHECK(P.gap_angle >= 0 && P.gap_angle < 2 * kPi, "gap angle in [0, 2pi)");
  REGRIP_CHECK(P.ring_segments >= 3 && P.tube_segments >= 3, "segment counts");
  const int nu = P.ring_segments, nv = P.tube_segments;
  const bool closed = P.gap_angle == 0.0;
  const int rings = closed ? nu : nu + 1;
  const double theta0 = P.gap_angle / 2.0;
  const double span = 2 * kPi - P.gap_angle;
  Mesh m;
  for (int i = 0; i < rings; ++i) {
    const double th = theta0 + span * i / nu;
    const Eigen::Vector3d radial(std::cos(th), std::sin(th), 0.0);
    for (int j = 0; j < nv; ++j) {
      const double ph = 2 * kPi * j / nv;
      m.vertices.push_back((P.major_radius + P.minor_radius * std::cos(ph)) * radial +
                           P.minor_radius * std::sin(ph) * Eigen::Vector3d::UnitZ());
    }
  }
  auto id = [&](int i, int j) { return (i % rings) * nv + (j % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) addQuad(m, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  if (!closed) {
    // End caps: a fan around the tube's centre at each end.
    for (int end = 0; end < 2; ++end) {
      const int i = end == 0 ? 0 : nu;
      const double th = theta0 + span * i / nu;
      const int c = int(m.vertices.size());
      m.vertices.push_back(P.major_radius * Eigen::Vector3d(std::cos(th), std::sin(th), 0.0));
      for (int j = 0; j < nv; ++j) {
        // Wound against the adjoining tube quads' edges, so every edge pairs up.
        if (end == 0)
          m.triangles.push_back({c, id(i, j), id(i, j + 1)});
        else
          m.triangles.push_back({c, id(i, j + 1), id(i, j)});
      }
    }
  }
  return m;
}

namespace {

// plateWithHoles, in steps: the holes' square cells (checked), the tensor grid
// their edges span, then the faces and outer walls, then each hole's rim.

/// A hole's square grid cell [x0, x1] x [z0, z1], its centre c and radius r.
struct HoleCell {
  double x0, x1, z0, z1;
  Eigen::Vector2d c;
  double r;
};

/// Each hole sits in a square grid cell of half-side s; the cells' edges become
/// grid lines. One s for all holes (from the largest), so holes in a row share
/// their grid rows whatever their radii.
/// @throws InputError when a hole is not positive, leaves the plate or overlaps another.
std::vector<HoleCell> holeCells(const PlateParams& P) {
  const double hw = P.width / 2, hh = P.height / 2;
  std::vector<HoleCell> cells;
  double rmax = 0;
  for (const auto& h : P.holes) rmax = std::max(rmax, h.radius);
  const double s = 1.35 * rmax;
  for (std::size_t k = 0; k < P.holes.size(); ++k) {
    const auto& h = P.holes[k];
    const std::string field = "holes[" + std::to_string(k) + "]";
    if (!(h.radius > 0)) throw InputError("", field, "hole radius must be positive");
    if (h.center.x() - s < -hw || h.center.x() + s > hw || h.center.y() - s < -hh || h.center.y() + s > hh)
      throw InputError("", field, "hole (with a rim of 0.35 times the largest radius) must lie inside the plate");
    cells.push_back({h.center.x() - s, h.center.x() + s, h.center.y() - s, h.center.y() + s, h.center, h.radius});
  }
  auto overlaps = [](double a0, double a1, double b0, double b1) { return a0 < b1 - 1e-12 && b0 < a1 - 1e-12; };
  for (std::size_t a = 0; a < cells.size(); ++a)
    for (std::size_t b = a + 1; b < cells.size(); ++b) {
      const auto &A = cells[a], &B = cells[b];
      const bool sameX = std::abs(A.x0 - B.x0) < 1e-12 && std::abs(A.x1 - B.x1) < 1e-12;
      const bool sameZ = std::abs(A.z0 - B.z0) < 1e-12 && std::abs(A.z1 - B.z1) < 1e-12;
      const bool ox = overlaps(A.x0, A.x1, B.x0, B.x1), oz = overlaps(A.z0, A.z1, B.z0, B.z1);
      if ((ox && oz) || (ox && !sameX) || (oz && !sameZ))
        throw InputError("", "holes[" + std::to_string(b) + "]",
                         "holes must be apart, and aligned (same x or same z) where their cells overlap in one axis");
    }
  return cells;
}

/// Grid lines along one axis (x when isX, else z) over [lo, hi]: the plate's edges
/// and the cells' edges; a cell's span is split into n parts.
std::vector<double> gridLines(double lo, double hi, bool isX, const std::vector<HoleCell>& cells, int n) {
  std::vector<double> br{lo, hi};
  for (const auto& c : cells) {
    br.push_back(isX ? c.x0 : c.z0);
    br.push_back(isX ? c.x1 : c.z1);
  }
  std::sort(br.begin(), br.end());
  br.erase(std::unique(br.begin(), br.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }), br.end());
  std::vector<double> pts;
  for (std::size_t i = 0; i + 1 < br.size(); ++i) {
    bool isCell = false;
    for (const auto& c : cells)
      if (std::abs((isX ? c.x0 : c.z0) - br[i]) < 1e-12 && std::abs((isX ? c.x1 : c.z1) - br[i + 1]) < 1e-12)
        isCell = true;
    const int parts = isCell ? n : 1;
    for (int k = 0; k < parts; ++k) pts.push_back(br[i] + (br[i + 1] - br[i]) * k / parts);
  }
  pts.push_back(br.back());
  return pts;
}

int nearestIndex(const std::vector<double>& v, double x) {
  return int(
      std::min_element(v.begin(), v.end(), [x](double a, double b) { return std::abs(a - x) < std::abs(b - x); }) -
      v.begin());
}

/// The plate's tensor grid: vertex (ix, iz) on the front (+y) face is F, on the back B.
struct PlateGrid {
  std::vector<double> xs, zs;
  int NX() const { return int(xs.size()); }
  int NZ() const { return int(zs.size()); }
  int F(int ix, int iz) const { return iz * NX() + ix; }
  int B(int ix, int iz) const { return NX() * NZ() + F(ix, iz); }
};

/// A hole cell's index range on the grid.
struct CellRange {
  int ix0, ix1, iz0, iz1;
};

/// The front and back faces outside the holes' cells, and the outer walls.
void addFacesAndOuterWalls(Mesh& m, const PlateGrid& g, const std::vector<CellRange>& ranges) {
  const int NX = g.NX(), NZ = g.NZ();
  std::vector<char> inHole((NX - 1) * (NZ - 1), 0);
  for (const auto& ci : ranges)
    for (int iz = ci.iz0; iz < ci.iz1; ++iz)
      for (int ix = ci.ix0; ix < ci.ix1; ++ix) inHole[iz * (NX - 1) + ix] = 1;
  // With x right and z up, the front face (normal +y) needs triangles that
  // run clockwise in (x, z), since z x x = +y.
  for (int iz = 0; iz + 1 < NZ; ++iz)
    for (int ix = 0; ix + 1 < NX; ++ix) {
      if (inHole[iz * (NX - 1) + ix]) continue;
      addQuad(m, g.F(ix, iz), g.F(ix, iz + 1), g.F(ix + 1, iz + 1), g.F(ix + 1, iz));
      addQuad(m, g.B(ix, iz), g.B(ix + 1, iz), g.B(ix + 1, iz + 1), g.B(ix, iz + 1));
    }
  // Outer walls, walking the boundary counter-clockwise in (x, z).
  std::vector<std::pair<int, int>> loop;
  for (int ix = 0; ix < NX - 1; ++ix) loop.push_back({ix, 0});
  for (int iz = 0; iz < NZ - 1; ++iz) loop.push_back({NX - 1, iz});
  for (int ix = NX - 1; ix > 0; --ix) loop.push_back({ix, NZ - 1});
  for (int iz = NZ - 1; iz > 0; --iz) loop.push_back({0, iz});
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const auto [ax, az] = loop[k];
    const auto [bx, bz] = loop[(k + 1) % loop.size()];
    addQuad(m, g.F(ax, az), g.F(bx, bz), g.B(bx, bz), g.B(ax, az));
  }
}

/// One hole: the annulus between its cell's square boundary and the rim circle,
/// front and back, and the cylindrical wall. The rim vertices are the square's
/// boundary vertices projected radially onto the circle, so they pair up.
void addHole(Mesh& m, const PlateGrid& g, const HoleCell& c, const CellRange& ci, double ht) {
  std::vector<std::pair<int, int>> sq;  // counter-clockwise in (x, z)
  for (int ix = ci.ix0; ix < ci.ix1; ++ix) sq.push_back({ix, ci.iz0});
  for (int iz = ci.iz0; iz < ci.iz1; ++iz) sq.push_back({ci.ix1, iz});
  for (int ix = ci.ix1; ix > ci.ix0; --ix) sq.push_back({ix, ci.iz1});
  for (int iz = ci.iz1; iz > ci.iz0; --iz) sq.push_back({ci.ix0, iz});
  const int rimF = int(m.vertices.size());
  const int K = int(sq.size());
  for (int side = 0; side < 2; ++side)
    for (const auto& [ix, iz] : sq) {
      const double ang = std::atan2(g.zs[iz] - c.c.y(), g.xs[ix] - c.c.x());
      m.vertices.emplace_back(c.c.x() + c.r * std::cos(ang), side == 0 ? ht : -ht, c.c.y() + c.r * std::sin(ang));
    }
  auto RF = [&](int k) { return rimF + (k % K); };
  auto RB = [&](int k) { return rimF + K + (k % K); };
  for (int k = 0; k < K; ++k) {
    const auto [ax, az] = sq[k];
    const auto [bx, bz] = sq[(k + 1) % K];
    addQuad(m, g.F(ax, az), RF(k), RF(k + 1), g.F(bx, bz));
    addQuad(m, g.B(ax, az), g.B(bx, bz), RB(k + 1), RB(k));
    addQuad(m, RF(k), RB(k), RB(k + 1), RF(k + 1));
  }
}

}  // namespace

Mesh plateWithHoles(const PlateParams& P) {
  const int n = P.hole_segments_per_side;
  REGRIP_CHECK(n >= 2, "hole_segments_per_side >= 2");
  if (!(P.width > 0 && P.height > 0 && P.thickness > 0)) throw InputError("", "size", "plate sizes must be positive");
  const double hw = P.width / 2, hh = P.height / 2, ht = P.thickness / 2;
  const std::vector<HoleCell> cells = holeCells(P);
  const PlateGrid g{gridLines(-hw, hw, true, cells, n), gridLines(-hh, hh, false, cells, n)};

  Mesh m;
  for (int side = 0; side < 2; ++side)
    for (int iz = 0; iz < g.NZ(); ++iz)
      for (int ix = 0; ix < g.NX(); ++ix) m.vertices.emplace_back(g.xs[ix], side == 0 ? ht : -ht, g.zs[iz]);
  std::vector<CellRange> ranges;
  for (const auto& c : cells)
    ranges.push_back(
        {nearestIndex(g.xs, c.x0), nearestIndex(g.xs, c.x1), nearestIndex(g.zs, c.z0), nearestIndex(g.zs, c.z1)});
  addFacesAndOuterWalls(m, g, ranges);
  for (std::size_t h = 0; h < cells.size(); ++h) addHole(m, g, cells[h], ranges[h], ht);
  return m;
}

Mesh twistedBar(const TwistedBarParams& P) {
  if (!(P.length > 0)) throw InputError("", "length", "must be positive");
  if (!(P.width > 0)) throw InputError("", "width", "must be positive");
  if (!(P.thickness > 0)) throw InputError("", "thickness", "must be positive");
  if (!std::isfinite(P.twist)) throw InputError("", "twist", "must be finite");
  if (P.segments < 2 || P.segments % 2 != 0) throw InputError("", "segments", "must be even and at least 2");
  if (P.width_segments < 1) throw InputError("", "width_segments", "must be at least 1");
  if (P.thickness_segments < 1) throw InputError("", "thickness_segments", "must be at least 1");
  // The section's boundary, counter-clockwise in (y, z) seen from +x (y x z = x):
  // along -z's side in +y, up the +y side, back along +z's, down the -y side.
  const double a = P.width / 2, b = P.thickness / 2;
  std::vector<Eigen::Vector2d> ring;
  const int nw = P.width_segments, nt = P.thickness_segments;
  for (int k = 0; k < nw; ++k) ring.emplace_back(-a + P.width * k / nw, -b);
  for (int k = 0; k < nt; ++k) ring.emplace_back(a, -b + P.thickness * k / nt);
  for (int k = 0; k < nw; ++k) ring.emplace_back(a - P.width * k / nw, b);
  for (int k = 0; k < nt; ++k) ring.emplace_back(-a, b - P.thickness * k / nt);
  const int K = int(ring.size()), n = P.segments;
  Mesh m;
  for (int i = 0; i <= n; ++i) {
    const double x = -P.length / 2 + P.length * i / n;
    const double th = P.twist * x / P.length;
    const double c = std::cos(th), s = std::sin(th);
    for (const auto& uv : ring) m.vertices.emplace_back(x, c * uv.x() - s * uv.y(), s * uv.x() + c * uv.y());
  }
  auto id = [K](int i, int k) { return i * K + (k % K); };
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < K; ++k) {
      // Quad a-b-c-d counter-clockwise seen from outside: along the ring, then along +x.
      const int qa = id(i, k), qb = id(i, k + 1), qc = id(i + 1, k + 1), qd = id(i + 1, k);
      if (i % 2 == 0) {
        addQuad(m, qa, qb, qc, qd);  // diagonal a-c
      } else {
        m.triangles.push_back({qa, qb, qd});  // diagonal b-d
        m.triangles.push_back({qb, qc, qd});
      }
    }
  // End caps: fans around the axis, the +x end counter-clockwise seen from +x.
  for (int end = 0; end < 2; ++end) {
    const int i = end == 0 ? 0 : n;
    const int c = int(m.vertices.size());
    m.vertices.emplace_back(end == 0 ? -P.length / 2 : P.length / 2, 0.0, 0.0);
    for (int k = 0; k < K; ++k) {
      if (end == 0)
        m.triangles.push_back({c, id(i, k + 1), id(i, k)});
      else
        m.triangles.push_back({c, id(i, k), id(i, k + 1)});
    }
  }
  return m;
}

}  // namespace regrip::geometry
