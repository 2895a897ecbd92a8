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

/// Hertz contact with an elliptical patch (Johnson, Contact Mechanics §4.2): the bodies' initial
/// separation is h = x²/(2R₁) + y²/(2R₂), R₁ and R₂ the relative principal radii
/// (1/R₁ = 1/R₁′ + 1/R₁″ of the two bodies' curvatures in the x–z plane, likewise y; principal
/// axes aligned), one body elastic (E, ν), the other rigid. With A = 1/(2R₁), B = 1/(2R₂) and the
/// patch x²/a₁² + y²/a₂² ≤ 1, p = p0 √(1 − x²/a₁² − y²/a₂²), the eccentricity e of the larger
/// semi-axis solves B/A = ((a_max/a_min)² E(e) − K(e)) / (K(e) − E(e)) (A, B swapped when
/// R₂ > R₁), K, E the complete elliptic integrals, and a_max³ = 3F(K − E)/(2π A_min E* e²).
struct HertzEllipticalContact {
  double semi_axis_1 = 0.0;    ///< a₁ (m), along x (the direction of R₁)
  double semi_axis_2 = 0.0;    ///< a₂ (m), along y; a₁ > a₂ when R₁ > R₂
  double eccentricity = 0.0;   ///< e = √(1 − a_min²/a_max²)
  double approach = 0.0;       ///< δ = p0 a_min K(e) / E* (m), half-space
  double peak_pressure = 0.0;  ///< p0 = 3F / (2π a₁ a₂) (Pa)
  /// √(a₁a₂) (m), the radius of the circle of the same area
  double equivalent_radius = 0.0;
};

/// Elliptical Hertz contact; R₁ = R₂ gives hertz_sphere_on_plane with R = R₁.
/// @throws InvalidInput unless R₁, R₂ > 0, F ≥ 0, E > 0, −1 < ν < 0.5.
HertzEllipticalContact hertz_elliptical(double radius_1, double radius_2, double youngs_modulus,
                                        double poissons_ratio, double force);

}  // namespace softgrasp::fem
