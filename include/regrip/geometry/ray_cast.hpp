#pragma once
// Rays against a triangle mesh (Moller-Trumbore, every triangle: no acceleration
// structure, linear in the triangle count), and inside tests for closed meshes by
// the parity of crossings. Used by the antipodal grasp sampler to find the surface
// opposite a point (grasps/antipodal.hpp) and by the touch check to tell a finger
// sunk wholly inside an object from one beside it (docs/robot.md, "The touch check").
#include <optional>

#include "regrip/geometry/mesh.hpp"

namespace regrip::geometry {

struct RayHit {
  double t = 0;                                      ///< distance along the unit direction [m]
  int triangle = -1;                                 ///< index in Mesh::triangles
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< the triangle's unit normal, outward as wound
};

/// The nearest hit of origin + t * direction with t > t_min (direction normalised
/// here; triangles hit from either side). nullopt when the ray misses.
std::optional<RayHit> castRay(const Mesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                              double t_min = 0);

/// True when `p` is inside the closed mesh (Mesh::isWatertight): the majority of
/// three rays in fixed, skew directions cross the surface an odd number of times
/// (a ray grazing an edge or a vertex can count a crossing twice; three rays outvote it).
bool containsPoint(const Mesh& mesh, const Eigen::Vector3d& p);

/// The unit normal of triangle `i`, outward as wound (counter-clockwise seen from outside).
Eigen::Vector3d triangleNormal(const Mesh& mesh, int i);

/// The area of triangle `i` [m^2].
double triangleArea(const Mesh& mesh, int i);

}  // namespace regrip::geometry
