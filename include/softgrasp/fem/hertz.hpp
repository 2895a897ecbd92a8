#pragma once
/// @file
/// Hertz's solution for an elastic sphere on a rigid plane (REFERENCES §3): the reference the
/// FEM is verified against and the estimate used to grade fingertip meshes.

namespace softgrasp::fem {

/// Hertz contact of an elastic sphere (radius R, E, ν) pressed on a rigid plane by a force F.
struct HertzContact {
  double contact_radius = 0.0;  ///< a = (3FR/(4E*))^(1/3) (m), E* = E/(1−ν²).
  double approach = 0.0;        ///< δ = a²/R (m), for a half-space (no finite-body compliance).
  double peak_pressure = 0.0;   ///< p0 = 3F/(2πa²) (Pa); p(r) = p0 √(1 − r²/a²).
  double max_torque_per_mu = 0.0;  ///< τ_max/μ = (3π/16) F a (N·m), full sliding about the centre.
  double e_z = 0.0;                ///< e_z = τ_max/(μF) = 3πa/16 (m), paper eq. 3 convention.
};

/// Hertz sphere-on-plane quantities. 1/R = 1/R1 + 1/R2 for two curved bodies.
/// @throws InvalidInput unless R > 0, F ≥ 0, E > 0, −1 < ν < 0.5.
HertzContact hertz_sphere_on_plane(double radius, double youngs_modulus, double poissons_ratio,
                                   double force);

}  // namespace softgrasp::fem
