#pragma once
/// @file
/// Coulomb friction of a converged contact patch for a prescribed relative rotation about a
/// centre of rotation (COR) in the contact plane (paper eq. 5, §IV-B; REFERENCES §4): the slip
/// direction v̂_i of every contact node is known, so the friction force μλ_i v̂_i is linear in λ.
/// Sampling CORs gives points (f_t, τ) of the limit surface, fitted by a least-squares ellipsoid;
/// the pure-torsion COR (f_t = 0) gives the torque-only point. Friction is evaluated on the
/// frictionless patch: it does not feed back into the deformation (not done yet).

#include <Eigen/Core>
#include <vector>

#include "softgrasp/fem/contact/plane_contact.hpp"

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
/// object is μλ_i v̂_i along that direction (eq. 5), none on a node at the COR (within 1e-12 of
/// the patch size). r_i are the deformed contact nodes projected on the plane.
/// @throws InvalidInput if the result did not converge, μ < 0, or the COR is not finite.
FrictionSample compute_rotation_friction(const TetMesh& mesh, const PlaneContactResult& result,
                                         const Vec3& center_of_rotation, double mu);

/// compute_rotation_friction for each COR (limit-surface samples). @throws as above.
std::vector<FrictionSample> sample_limit_surface(const TetMesh& mesh,
                                                 const PlaneContactResult& result,
                                                 const std::vector<Vec3>& centers, double mu);

/// CORs for sampling the limit surface: the COP, then for each distance d = factor × `scale`
/// (m, > 0; e.g. the contact radius) the points COP + d(cos θ_k t1 + sin θ_k t2), θ_k = 2πk /
/// `directions`. A far COR gives nearly pure sliding (|f_t| → μF, τ → 0), the COP pure torsion.
/// @throws InvalidInput on a non-converged result, scale ≤ 0, an empty or non-positive factor
///   list, or directions < 1.
std::vector<Vec3> limit_surface_centers(const PlaneContactResult& result, double scale,
                                        const std::vector<double>& distance_factors = {0.25, 0.5,
                                                                                       1.0, 2.0,
                                                                                       4.0, 16.0},
                                        int directions = 8);

/// The least-squares ellipsoid through limit-surface samples, centred at the origin (Coulomb
/// friction is odd: the reversed rotation gives −(f, τ)), in the scaled coordinates
/// x = (f_t1 / f_s, f_t2 / f_s, τ / τ_s) with f_s, τ_s the largest |f_t| and |τ| of the
/// samples: xᵀ A x = 1, A symmetric (6 unknowns, fitted linearly to xᵀAx = 1). Off-diagonal
/// force–torque terms capture asymmetric patches, whose largest torque is not at f_t = 0.
struct LimitSurfaceEllipsoid {
  Eigen::Matrix3d shape = Eigen::Matrix3d::Identity();  ///< A (scaled coordinates)
  double force_scale = 0.0;                             ///< f_s (N)
  double torque_scale = 0.0;                            ///< τ_s (N·m)
  bool positive_definite = false;  ///< A > 0: a true ellipsoid (the other numbers need it)
  /// Radial residual of sample i: ρ_i − 1 with ρ_i = √(x_iᵀ A x_i) (negative inside, relative):
  /// root mean square and largest magnitude over the samples.
  double rms_residual = 0.0;
  double max_residual = 0.0;
  double torque_at_zero_force = 0.0;  ///< τ_s / √A_ττ (N·m): the ellipsoid's torque at f_t = 0
  double max_torque = 0.0;            ///< τ_s √((A⁻¹)_ττ) (N·m): its largest torque
  /// (f_t1, f_t2) (N) at the largest torque: A⁻¹e_τ/√(e_τᵀA⁻¹e_τ), scaled; 0 for symmetric patches.
  Eigen::Vector2d force_at_max_torque = Eigen::Vector2d::Zero();
};

/// Fits the ellipsoid. @throws InvalidInput with fewer than 6 samples, non-finite values, or
/// samples that do not determine A (rank < 6: e.g. all on one line or in one plane).
LimitSurfaceEllipsoid fit_limit_surface(const std::vector<FrictionSample>& samples);

/// The pure-torsion point of the limit surface: the COR c in the contact plane where the net
/// friction force vanishes, f_t(c) = 0 (2-D Newton from the COP with a central-difference
/// Jacobian, step 1e-6 × the patch size). There the torque is the same about every point; for
/// a symmetric patch c = COP and τ = ContactPatch::max_torque. Because friction does not yet
/// deform the finger, the tractions (and the COP) do not depend on the COR, so "the COR at the
/// COP of the resulting traction" is consistent at once; this is the non-trivial iteration.
struct PureTorsion {
  Vec3 center_of_rotation = Vec3::Zero();  ///< c (m), world, on the contact plane
  double torque = 0.0;                     ///< τ about n (N·m)
  double force_residual = 0.0;             ///< |f_t(c)| / (μ F) at the end
  int iterations = 0;
  bool converged = false;  ///< force_residual ≤ tolerance within max_iterations
};

/// @throws InvalidInput as compute_rotation_friction, or max_iterations < 1, tolerance ≤ 0.
PureTorsion compute_pure_torsion(const TetMesh& mesh, const PlaneContactResult& result, double mu,
                                 int max_iterations = 30, double tolerance = 1e-10);

}  // namespace softgrasp::fem
