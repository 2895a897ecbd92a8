#pragma once
// Private: the contact patch measures shared by the contact solvers.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <functional>
#include <vector>

#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"

namespace softgrasp::fem::internal {

// Canonical tangents of REFERENCES §1 for the contact normal n.
void canonical_tangents(const Vec3& n, Vec3* t1, Vec3* t2);

// Area of the part of triangle (p[0..2]) where the linearly interpolated φ is negative.
double negative_part_area(const std::array<Eigen::Vector2d, 3>& p,
                          const std::array<double, 3>& phi);

// Andrew's monotone chain: indices into pts of the convex hull, counter-clockwise.
std::vector<std::size_t> convex_hull_2d(const std::vector<Eigen::Vector2d>& pts);

// The rigid surface as the patch measures see it: the unit outward normal m_i per node (the
// direction of its contact force) and the closest point (with its normal) of the displaced
// surface to a point.
struct PatchGeometry {
  std::function<Vec3(int node)> normal;
  std::function<SurfacePoint(const Vec3& x)> project;
};

// A curved rigid body moved by δ d (the curved solves, linear and Newton): the force directions
// are result's per-node contact_normal (which must outlive the geometry), the surface point of
// x is the closest point of the displaced body.
inline PatchGeometry displaced_surface_geometry(const RigidSurface& surface, const Vec3& d,
                                                double delta, const PlaneContactResult& result) {
  PatchGeometry geometry;
  geometry.normal = [&result](int node) -> Vec3 {
    return result.contact_normal.row(node).transpose();
  };
  geometry.project = [surface, d, delta](const Vec3& x) {
    SurfacePoint sp = closest_surface_point(surface, x - delta * d, d);
    sp.point += delta * d;
    return sp;
  };
  return geometry;
}

// Fills result->patch from result's displacement, traction, gap, in_contact: COP projected on
// the surface, tangent-plane frame there, τ_max, hull, area (projected on the tangent plane) and
// surface_area; K (3N×3N) gives the nodal normal stiffness k_i = m_iᵀK_ii m_i of the area
// indicator φ = k g − λ.
void measure_patch(const TetMesh& mesh, const Eigen::SparseMatrix<double>& K,
                   const PatchGeometry& geometry, double mu, double F, PlaneContactResult* result);

// The plane case: unit outward normal m through plane_point, displaced by result->approach.
void measure_patch(const TetMesh& mesh, const Eigen::SparseMatrix<double>& K, const Vec3& m,
                   const Vec3& plane_point, double mu, double F, PlaneContactResult* result);

}  // namespace softgrasp::fem::internal
