#include "regrip/geometry/convex_hull.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/Geometry>
#include <cstdio>
#include <unordered_map>

namespace regrip::geometry {

ConvexHullResult convexHull(const std::vector<Eigen::Vector3d>& points) {
  ConvexHullResult r;
  if (points.size() < 4) {
    r.status = ConvexHullResult::Status::kDegenerate;
    r.message = "fewer than 4 points";
    return r;
  }
  std::vector<coordT> coords;
  coords.reserve(3 * points.size());
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  // qhull writes its errors to a FILE: capture them for the message.
  char* err_text = nullptr;
  std::size_t err_size = 0;
  FILE* err = open_memstream(&err_text, &err_size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, err);
  char flags[] = "qhull Qt";
  const int exit_code = qh_new_qhull(qh, 3, int(points.size()), coords.data(), False, flags, nullptr, err);
  if (exit_code == 0) {
    std::unordered_map<int, int> index;  // input point -> hull vertex
    auto vertexOf = [&](vertexT* v) {
      const int id = qh_pointid(qh, v->point);
      const auto [it, inserted] = index.emplace(id, int(r.hull.vertices.size()));
      if (inserted) r.hull.vertices.push_back(points[std::size_t(id)]);
      return it->second;
    };
    facetT* facet;
    FORALLfacets {
      if (facet->upperdelaunay && qh->ATinfinity) continue;
      std::array<int, 3> t{};
      int k = 0;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) {
        if (k < 3) t[std::size_t(k)] = vertexOf(vertex);
        ++k;
      }
      if (k != 3) continue;  // "Qt" makes every facet a triangle
      // Orient counter-clockwise seen from outside, along qhull's outward normal.
      const Eigen::Vector3d n(facet->normal[0], facet->normal[1], facet->normal[2]);
      const auto& V = r.hull.vertices;
      if ((V[std::size_t(t[1])] - V[std::size_t(t[0])]).cross(V[std::size_t(t[2])] - V[std::size_t(t[0])]).dot(n) < 0)
        std::swap(t[1], t[2]);
      r.hull.triangles.push_back(t);
    }
  } else {
    r.status = ConvexHullResult::Status::kDegenerate;
  }
  qh_freeqhull(qh, !qh_ALL);
  int cur_long = 0, tot_long = 0;
  qh_memfreeshort(qh, &cur_long, &tot_long);
  std::fclose(err);
  if (!r.ok()) {
    r.message = err_text ? std::string(err_text, err_size) : "qhull failed";
    // qhull's first line is the one that says why.
    if (const auto nl = r.message.find('\n', 1); nl != std::string::npos) r.message.resize(nl);
    r.hull = {};
  }
  std::free(err_text);
  return r;
}

}  // namespace regrip::geometry
