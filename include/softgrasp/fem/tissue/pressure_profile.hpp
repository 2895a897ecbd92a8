#pragma once
/// @file
/// Radial contact-pressure profile of a solved patch, ring-integrated from the nodal contact
/// forces (nodal λ_i/A_i is noisy by 15–25 %, REFERENCES §4), and its fits to the two shapes of
/// the fingertip literature: Hertz's p0 √(1 − r²/a²) (REFERENCES §3) and the inverted
/// paraboloid p0 (1 − r²/a²) reported for human fingerpads (Pawluk & Howe 1999, REFERENCES §6).

#include <vector>

namespace softgrasp::fem {

/// The shapes a radial pressure profile is compared with.
enum class PressureShape {
  kParaboloid,  ///< p0 (1 − r²/a²) for r < a: force π p0 a² / 2, τ_max = (8/15) μ F a
  kHertz,       ///< p0 √(1 − r²/a²) for r < a: force 2π p0 a² / 3, τ_max = (3π/16) μ F a
};

/// "paraboloid", "hertz".
const char* to_string(PressureShape shape);

/// One shape fitted to the nodal forces through their cumulative distribution: with the nodes
/// sorted by r, C_i = (Σ_{j<i} f_j + f_i/2)/F against the shape's C(r) = 1 − (1 − r²/a²)²
/// (paraboloid) or 1 − (1 − r²/a²)^{3/2} (Hertz), 1 beyond a; a by golden-section search, p0
/// from the total force (p0 = 2F/(πa²) or 3F/(2πa²)). The cumulative force integrates the
/// pressure, so it is far less noisy than nodal or narrow-ring pressures (REFERENCES §4).
struct PressureShapeFit {
  PressureShape shape = PressureShape::kParaboloid;
  double peak_pressure = 0.0;   ///< p0 (Pa)
  double contact_radius = 0.0;  ///< a (m)
  /// rms over the nodes of C_i − C(r_i) (a fraction of F, dimensionless).
  double residual = 0.0;
  std::vector<double> ring_model;  ///< the fitted shape's mean pressure over each ring (Pa)
};

/// Ring-integrated radial pressure profile and the two fits.
struct PressureProfile {
  std::vector<double> ring_inner;     ///< inner ring radius r_k (m), r_0 = 0
  std::vector<double> ring_outer;     ///< outer ring radius r_{k+1} (m)
  std::vector<double> ring_pressure;  ///< Σ_{i in ring} f_i / (π (r_{k+1}² − r_k²)) (Pa)
  PressureShapeFit paraboloid;
  PressureShapeFit hertz;
  /// The shape with the smaller residual (paraboloid on a tie).
  PressureShape better = PressureShape::kParaboloid;
};

/// Bins nodal normal forces f_i (N, ≥ 0) at distances r_i (m, ≥ 0) from the pressure centre
/// into `rings` equal-width rings over [0, outer_radius] (forces beyond it go into the last ring)
/// and fits both shapes (PressureShapeFit), each a searched in [0.5, 1.5] × outer_radius. Nodal
/// forces are the consistent loads over each node's tributary area, so a ring's pressure is
/// accurate only when the ring is a few node spacings wide (choose `rings` accordingly).
/// @param outer_radius the patch radius the rings cover (m, > 0), e.g. the largest contact-node
///   distance plus half a node spacing.
/// @throws InvalidInput on mismatched sizes, no force, negative or non-finite values, rings < 2
///   or outer_radius ≤ 0.
PressureProfile compute_pressure_profile(const std::vector<double>& radius,
                                         const std::vector<double>& force, double outer_radius,
                                         int rings);

/// Cumulative force fraction C(r) of the unit shape for contact radius a (1 for r ≥ a).
double cumulative_fraction(PressureShape shape, double r, double a);

/// Area average of the unit shape (p0 = 1) over the ring r0 ≤ r ≤ r1 for contact radius a:
/// exact integrals (paraboloid 1 − (r0² + r1²)/(2a²); Hertz
/// (2/3)[(1 − r0²/a²)^{3/2} − (1 − r1²/a²)^{3/2}] a² / (r1² − r0²)), both clipped at r = a.
double ring_average(PressureShape shape, double r0, double r1, double a);

}  // namespace softgrasp::fem
