#pragma once
// Private: the contact patch measures shared by the contact solvers.

#include <Eigen/SparseCore>

#include "softgrasp/fem/plane_contact.hpp"

namespace softgrasp::fem::internal {

// Canonical tangents of REFERENCES §1 for the contact normal n.
void canonical_tangents(const Vec3& n, Vec3* t1, Vec3* t2);

// Fills result->patch from result's displacement, traction, gap, in_contact and approach for the
// plane with unit outward normal m through plane_point; K (3N×3N) gives the nodal normal
// stiffness k_i = mᵀK_ii m of the area indicator φ = k g − λ.
void measure_patch(const TetMesh& mesh, const Eigen::SparseMatrix<double>& K, const Vec3& m,
                   const Vec3& plane_point, double mu, double F, PlaneContactResult* result);

}  // namespace softgrasp::fem::internal
