#pragma once
/// @file
/// Coulomb friction of a converged contact patch for a prescribed relative rotation about a
/// centre of rotation (COR) in the contact plane (paper eq. 5, §IV-B; REFERENCES §4): the slip
/// direction v̂_i of every contact node is known, so the friction force μλ_i v̂_i is linear in λ.
/// Sampling CORs gives points (f_t, τ) of the limit surface. Friction is evaluated on the
/// frictionless patch: it does not feed back into the deformation (not done yet).

#include <vector>

#include "softgrasp/fem/plane_contact.hpp"

namespace softgrasp::fem {

/// Friction that the finger applies to the object while it turns about a COR.
struct FrictionSample {
  Vec3 center_of_rotation = Vec3::Zero();  ///< the COR, projected on the contact plane (m)
  Vec3 force = Vec3::Zero();  ///< f_t = μ Σλ_i v̂_i (N), world frame, in the contact plane
  /// τ = Σ ((r_i − COP) × μλ_i v̂_i)·n (N·m), about the normal n = t1 × t2 (into the object)
  /// through the pressure centre; τ = τ_max when the COR is the COP.
  double torque = 0.0;
  double force_t1 = 0.0;  ///< f_t·t1 (N), the patch's plane frame
  double force_t2 = 0.0;  ///< f_t·t2 (N)
};

/// Friction for the finger turning by a positive angle about n through `center_of_rotation`
/// relative to the object: the finger's node i slides along n × (r_i − c); the friction on the
/// object is μλ_i v̂_i along that direction (eq. 5), none on a node exactly at the COR. r_i are
/// the deformed contact nodes projected on the plane.
/// @throws InvalidInput if the result did not converge, μ < 0, or the COR is not finite.
FrictionSample compute_rotation_friction(const TetMesh& mesh, const PlaneContactResult& result,
                                         const Vec3& center_of_rotation, double mu);

/// compute_rotation_friction for each COR (limit-surface samples). @throws as above.
std::vector<FrictionSample> sample_limit_surface(const TetMesh& mesh,
                                                 const PlaneContactResult& result,
                                                 const std::vector<Vec3>& centers, double mu);

}  // namespace softgrasp::fem
