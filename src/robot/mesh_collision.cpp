#include "regrip/robot/mesh_collision.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cstdio>
#include <set>

#include "regrip/geometry/convex_hull.hpp"
#include "regrip/robot/model.hpp"

namespace regrip::robot {

namespace {

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvhOf(const geometry::Mesh& m) {
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> pts(m.vertices.begin(), m.vertices.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(m.triangles.size());
  for (const auto& t : m.triangles) tris.emplace_back(t[0], t[1], t[2]);
  bvh->beginModel(int(tris.size()), int(pts.size()));
  bvh->addSubModel(pts, tris);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

std::shared_ptr<const fcl::Convexd> convexOf(const geometry::Mesh& hull) {
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(hull.vertices.begin(), hull.vertices.end());
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(4 * hull.triangles.size());
  for (const auto& t : hull.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  auto convex = std::make_shared<fcl::Convexd>(vertices, int(hull.triangles.size()), faces);
  convex->computeLocalAABB();
  return convex;
}

}  // namespace

const char* toString(MeshCollision mode) {
  return mode == MeshCollision::kAuto ? "auto" : mode == MeshCollision::kHull ? "hull" : "mesh";
}

std::optional<MeshCollision> parseMeshCollision(const std::string& name) {
  if (name == "auto") return MeshCollision::kAuto;
  if (name == "hull") return MeshCollision::kHull;
  if (name == "mesh") return MeshCollision::kMesh;
  return std::nullopt;
}

MeshCollisionGeometry meshCollisionGeometry(const geometry::Mesh& mesh, MeshCollision mode, double max_deviation) {
  MeshCollisionGeometry g;
  auto h = geometry::convexHull(mesh.vertices);
  if (h.ok()) {
    if (mode != MeshCollision::kMesh) g.hull_deviation = hullDeviation(mesh, h.hull);
    if (mode == MeshCollision::kHull || (mode == MeshCollision::kAuto && g.hull_deviation <= max_deviation)) {
      g.hull = std::make_shared<const geometry::Mesh>(std::move(h.hull));
      g.fcl = convexOf(*g.hull);
      return g;
    }
    g.bound = convexOf(h.hull);
  } else if (mode != MeshCollision::kMesh) {
    g.note = "no hull (" + h.message + "): checked as its triangles";
  }
  g.fcl = bvhOf(mesh);
  return g;
}

double hullDeviation(const geometry::Mesh& mesh, const geometry::Mesh& hull) {
  // Hull vertices are mesh vertices (distance 0): sample the edges' midpoints and the faces'
  // centroids, where a hull face spanning a concavity stands farthest off the mesh.
  std::vector<Eigen::Vector3d> samples;
  std::set<std::pair<int, int>> edges;
  for (const auto& t : hull.triangles) {
    samples.push_back((hull.vertices[t[0]] + hull.vertices[t[1]] + hull.vertices[t[2]]) / 3);
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (edges.insert({std::min(a, b), std::max(a, b)}).second)
        samples.push_back((hull.vertices[a] + hull.vertices[b]) / 2);
    }
  }
  const auto bvh = bvhOf(mesh);
  const fcl::Sphered point(1e-12);
  const fcl::Transform3d I = fcl::Transform3d::Identity();
  double worst = 0;
  for (const auto& p : samples) {
    fcl::Transform3d X = fcl::Transform3d::Identity();
    X.translation() = p;
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(&point, X, bvh.get(), I, request, result);
    worst = std::max(worst, result.min_distance);
  }
  return worst;
}

MeshCollisionSummary summarizeMeshCollision(const RobotModel& model) {
  MeshCollisionSummary s;
  s.mode = model.meshCollision();
  for (const auto& link : model.links())
    for (const auto& p : link.collision) {
      if (p.kind != CollisionPrimitive::Kind::kMesh) continue;
      ++s.meshes;
      s.triangles += p.mesh->triangleCount();
      if (!p.hull) {
        if (p.hull_deviation > 0) s.as_triangles.push_back({link.name, p.hull_deviation});
        continue;
      }
      ++s.hulls;
      s.hull_vertices += p.hull->vertices.size();
      if (s.max_deviation_link.empty() || p.hull_deviation > s.max_deviation) {
        s.max_deviation = p.hull_deviation;
        s.max_deviation_link = link.name;
      }
    }
  return s;
}

std::string MeshCollisionSummary::str() const {
  if (meshes == 0) return "";
  char line[512];
  std::snprintf(line, sizeof line, "mesh collision (%s): %d meshes (%zu triangles), %d as hulls (%zu vertices)",
                toString(mode), meshes, triangles, hulls, hull_vertices);
  std::string out = line;
  if (hulls > 0) {
    std::snprintf(line, sizeof line, ", largest hull deviation %.2f mm (link %s)", max_deviation * 1e3,
                  max_deviation_link.c_str());
    out += line;
  }
  if (!as_triangles.empty()) {
    auto worst = as_triangles;
    std::stable_sort(worst.begin(), worst.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    std::snprintf(line, sizeof line, "; %zu as triangles, their hulls off by more than %.0f mm:", worst.size(),
                  kAutoHullDeviation * 1e3);
    out += line;
    for (std::size_t k = 0; k < worst.size(); ++k) {
      std::snprintf(line, sizeof line, "%s %s %.1f mm", k ? "," : "", worst[k].first.c_str(), worst[k].second * 1e3);
      out += line;
    }
  } else if (hulls < meshes) {
    out += hulls == 0 ? ", as triangles (mesh_collision: mesh)" : ", the others as triangles";
  }
  return out;
}

}  // namespace regrip::robot
