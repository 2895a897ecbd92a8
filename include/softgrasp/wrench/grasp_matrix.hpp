#pragma once
/// @file
/// The grasp matrix G and the contact-point quality measures computed from it.

#include <vector>

#include <Eigen/Core>

#include "softgrasp/contact/contact.hpp"

namespace softgrasp {

/// G (6 by Σc_i): for each contact the unit object wrenches [d; (p − c) × d/ρ] of its force
/// basis d ∈ {t1, t2, n}, plus the pure torsion [0; n] (a torque of ρ N·m, one scaled unit) for soft-finger and finite-area
/// contacts (at the pressure centre). Throws InvalidInput for a bad torque scale.
Eigen::Matrix<double, 6, Eigen::Dynamic> compute_grasp_matrix(const std::vector<Contact>& contacts,
                                                              const Vec3& reference,
                                                              double torque_scale);

struct GraspMatrixMeasures {
  double sigma_min = 0.0;  ///< smallest singular value of G (0 when rank < 6)
  double sigma_max = 0.0;  ///< largest singular value of G
  double isotropy = 0.0;   ///< sigma_min / sigma_max, in [0, 1]
  int rank = 0;            ///< numerical rank of G
};

GraspMatrixMeasures compute_grasp_matrix_measures(const std::vector<Contact>& contacts,
                                                  const Vec3& reference, double torque_scale);

}  // namespace softgrasp
