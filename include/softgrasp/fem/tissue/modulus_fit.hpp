#pragma once
/// @file
/// Fit of one tissue modulus E (ν fixed) to measured contact area against normal force (issue 7
/// item 4): least squares in log area, S(E) = Σ_k (ln A_model(F_k; E) − ln A_k)², minimised over
/// ln E by golden-section search on a bracket that is widened when the minimum lies at its edge.
/// Each evaluation of the model is a force sweep (e.g. press_tissue at the data forces).

#include <functional>
#include <string>
#include <vector>

namespace softgrasp::fem {

/// Measured points: forces F_k (N, > 0) and contact areas A_k (m², > 0), same length ≥ 1.
struct ContactAreaData {
  std::vector<double> forces;
  std::vector<double> areas;
};

/// The model: contact areas (m²) at `forces` for the modulus E (Pa); a non-finite or
/// non-positive area marks a force that did not converge (the evaluation then fails).
using ContactAreaModel =
    std::function<std::vector<double>(double modulus, const std::vector<double>& forces)>;

/// Options of fit_modulus (Pa).
struct ModulusFitOptions {
  double lower = 0.07e6;  ///< initial bracket [lower, upper] (Pa), 0 < lower < upper
  double upper = 0.2e6;   ///< (REFERENCES §6: Hertz fits of fingertips give 0.07–0.2 MPa)
  /// Hard limits the widened bracket may not cross (Pa).
  double min_modulus = 1e3;
  double max_modulus = 1e8;
  double tolerance = 1e-3;  ///< stop when the bracket on E is below this relative width, > 0
  int max_evaluations = 40;  ///< model evaluations (each a force sweep), ≥ 3
  double goal = 0.25;  ///< the per-point relative area residual goal (issue 7: 25 %)
};

/// Why a fit stopped.
enum class ModulusFitStatus {
  kConverged,       ///< bracket below tolerance with the minimum inside it
  kAtLimit,         ///< the minimum lies at min_modulus or max_modulus
  kMaxEvaluations,  ///< evaluation budget spent; `modulus` is the best value seen
  kModelFailed,     ///< the model failed (non-converged solve) at the best or bracketing E
};

/// "converged", "at_limit", "max_evaluations", "model_failed".
const char* to_string(ModulusFitStatus status);

/// The fit, returned by value.
struct ModulusFitResult {
  ModulusFitStatus status = ModulusFitStatus::kMaxEvaluations;
  double modulus = 0.0;  ///< E (Pa) with the least S
  /// rms log residual √(S/n) at `modulus` (≈ the rms relative area error)
  double rms_log_residual = 0.0;
  std::vector<double> model_areas;          ///< A_model(F_k; E) (m²)
  std::vector<double> relative_residuals;   ///< A_model/A_k − 1 per point
  double max_relative_residual = 0.0;       ///< max_k |A_model/A_k − 1|
  bool within_goal = false;                 ///< every |A_model/A_k − 1| ≤ goal
  int evaluations = 0;
  /// Every evaluation (E, S), in order (S = +inf for a failed evaluation).
  std::vector<std::pair<double, double>> history;
  std::string message;  ///< one line: what stopped the fit
};

/// Fits E. The data are validated first.
/// @throws InvalidInput on empty or mismatched data, a non-positive or non-finite force or area
///   (naming the index and value), or out-of-range options.
ModulusFitResult fit_modulus(const ContactAreaModel& model, const ContactAreaData& data,
                             const ModulusFitOptions& options = {});

}  // namespace softgrasp::fem
