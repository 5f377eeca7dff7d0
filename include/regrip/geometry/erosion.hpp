#pragma once
// Shrunken copies of shapes, for planning with relaxed constraints (docs/roadmap.md,
// "Growth without an operator"): a narrow passage between two objects widens by the
// depth each is eroded, and a path found among the eroded shapes is tightened back
// to the real ones step by step (iterative relaxation, Bayazit, Xie and Amato 2005).
//
// Erosion moves every face of a shape inward by `depth`. A box primitive loses
// 2 depth on each side length. A mesh moves each vertex to the point that lies
// `depth` inside the plane of every incident face, in the least-squares sense (the mitred offset of a polyhedron: exact
// on flat faces, edges and corners, close to the exact offset on a finely tessellated curved surface). The result is
// meant for collision checks of a relaxed problem, not for display: an erosion deeper
// than half the local thickness turns a wall inside out, so callers bound the depth
// by `thinnestWall`.
#include "regrip/geometry/mesh.hpp"

namespace regrip::geometry {

/// `mesh` with every face moved inward by `depth` >= 0 [m] (above). Topology and
/// vertex order are kept.
Mesh erodedMesh(const Mesh& mesh, double depth);

/// `shape` eroded by `depth` >= 0: a box stays a box (sides shrunk by 2 depth, at
/// least 1e-3 of their length), a mesh is erodedMesh.
Shape erodedShape(const Shape& shape, double depth);

/// The thickness of the shape's thin parts [m]: an inward ray is cast from the
/// centroid of the triangles (at most `max_rays` of them, evenly spread over the
/// list) along their inward normals, and the area-weighted `quantile` of the
/// distances to the far side is returned (a box: its shortest side). A 3 mm plate
/// gives 3 mm, a torus of tube radius r gives 2 r. 0 for an empty mesh.
double thinnestWall(const Shape& shape, double quantile = 0.05, int max_rays = 600);

}  // namespace regrip::geometry
