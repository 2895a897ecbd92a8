#pragma once
/// @file
/// Volume, centroid and inertia of closed meshes (divergence theorem) and primitives (closed
/// forms), and the torque scale ρ ("max radius", REFERENCES §1).

#include <Eigen/Core>

#include "softgrasp/core/types.hpp"
#include "softgrasp/object/primitives.hpp"
#include "softgrasp/object/triangle_mesh.hpp"

namespace softgrasp::object {

/// Mass properties of a solid of uniform density ρ_m: mass = ρ_m · volume, inertia about the
/// centroid = ρ_m · inertia_per_density.
struct MassProperties {
  double volume = 0.0;                                            ///< m³, > 0
  Vec3 centroid = Vec3::Zero();                                   ///< centre of mass (m)
  Eigen::Matrix3d inertia_per_density = Eigen::Matrix3d::Zero();  ///< about the centroid, m⁵
};

/// Exact mass properties of the polyhedron bounded by `mesh` (sum of signed tetrahedra from a
/// reference point, i.e. the divergence theorem), accurate for meshes far from the origin.
/// @throws InvalidInput "mass properties: mesh is not closed: edge (u, w) is shared by N face(s)"
/// when an edge is not shared by exactly two faces; "... oriented inconsistently along edge
/// (u, w) (faces f, g)" when both faces run along it in the same direction; "... is inside-out
/// (volume V m^3)" for negative volume; "... encloses no volume" for zero volume.
MassProperties compute_mass_properties(const TriangleMesh& mesh);

/// Closed forms: box a·b·c with I_xx = V(b² + c²)/12; sphere I = 2Vr²/5; cylinder (axis z)
/// I_zz = Vr²/2, I_xx = I_yy = V(3r² + h²)/12. Centroid at the origin.
MassProperties compute_mass_properties(const Primitive& primitive);

/// Largest distance from `reference` to a vertex of `mesh` (m): GraspIt!'s "max radius", the
/// default torque scale ρ (REFERENCES §1).
double max_radius(const TriangleMesh& mesh, const Vec3& reference);

/// Largest distance from `reference` to a point of the exact primitive (m).
double max_radius(const Primitive& primitive, const Vec3& reference);

}  // namespace softgrasp::object
