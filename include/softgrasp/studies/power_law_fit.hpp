#pragma once
/// @file
/// Least-squares power laws y = c·x^p fitted in log space: the contact radius a(f_n) and the max
/// torsional friction τ_max(f_n) of a force sweep (paper §IV-B, Fig. 3: a ∝ N^γ, τ_max ∝ N^{1+γ}).

#include <vector>

namespace softgrasp::studies {

/// A fitted power law y = c·x^p.
struct PowerLawFit {
  double coefficient = 0.0;   ///< c (units of y / units of x^p)
  double exponent = 0.0;      ///< p (dimensionless)
  double rms_residual = 0.0;  ///< √(mean (ln y − ln c − p ln x)²), dimensionless
};

/// Least squares of ln y = ln c + p ln x over the points (x_i, y_i).
/// @throws InvalidInput unless x and y have the same size ≥ 2, every value is > 0 and at least
///   two x are distinct.
PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace softgrasp::studies
