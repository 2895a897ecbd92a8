#include "softgrasp/fem/tissue/modulus_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {

const char* to_string(ModulusFitStatus status) {
  switch (status) {
    case ModulusFitStatus::kConverged:
      return "converged";
    case ModulusFitStatus::kAtLimit:
      return "at_limit";
    case ModulusFitStatus::kMaxEvaluations:
      return "max_evaluations";
    case ModulusFitStatus::kModelFailed:
      return "model_failed";
  }
  return "unknown";
}

namespace {

void validate(const ContactAreaData& data, const ModulusFitOptions& o) {
  if (data.forces.empty()) throw InvalidInput("modulus fit: data: no points");
  if (data.forces.size() != data.areas.size()) {
    throw InvalidInput(fmt::format("modulus fit: data: {} forces but {} areas", data.forces.size(),
                                   data.areas.size()));
  }
  for (std::size_t k = 0; k < data.forces.size(); ++k) {
    if (!(data.forces[k] > 0.0) || !std::isfinite(data.forces[k])) {
      throw InvalidInput(fmt::format("modulus fit: data.forces[{}]: must be finite and > 0 N, got {}",
                                     k, data.forces[k]));
    }
    if (!(data.areas[k] > 0.0) || !std::isfinite(data.areas[k])) {
      throw InvalidInput(fmt::format("modulus fit: data.areas[{}]: must be finite and > 0 m², got {}",
                                     k, data.areas[k]));
    }
  }
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw InvalidInput(fmt::format("modulus fit: {}: must be finite and > 0, got {}", name, v));
    }
  };
  positive(o.lower, "lower");
  positive(o.upper, "upper");
  positive(o.min_modulus, "min_modulus");
  positive(o.max_modulus, "max_modulus");
  positive(o.tolerance, "tolerance");
  positive(o.goal, "goal");
  if (!(o.lower < o.upper)) {
    throw InvalidInput(fmt::format("modulus fit: lower must be < upper, got [{}, {}] Pa", o.lower,
                                   o.upper));
  }
  if (!(o.min_modulus <= o.lower && o.upper <= o.max_modulus)) {
    throw InvalidInput(fmt::format(
        "modulus fit: [lower, upper] = [{}, {}] Pa must lie in [min_modulus, max_modulus] = [{}, {}]",
        o.lower, o.upper, o.min_modulus, o.max_modulus));
  }
  if (o.max_evaluations < 3) {
    throw InvalidInput(
        fmt::format("modulus fit: max_evaluations: must be >= 3, got {}", o.max_evaluations));
  }
}

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

ModulusFitResult fit_modulus(const ContactAreaModel& model, const ContactAreaData& data,
                             const ModulusFitOptions& options) {
  validate(data, options);
  ModulusFitResult result;
  std::map<double, std::vector<double>> areas_at;  // ln E → model areas
  auto cost = [&](double x) {
    const double e = std::exp(x);
    std::vector<double> a = model(e, data.forces);
    double s = 0.0;
    bool ok = a.size() == data.forces.size();
    for (std::size_t k = 0; ok && k < a.size(); ++k) {
      if (!(a[k] > 0.0) || !std::isfinite(a[k])) {
        ok = false;
        break;
      }
      const double d = std::log(a[k]) - std::log(data.areas[k]);
      s += d * d;
    }
    if (!ok) s = kInf;
    ++result.evaluations;
    result.history.emplace_back(e, s);
    areas_at[x] = std::move(a);
    return s;
  };
  const double x_min = std::log(options.min_modulus);
  const double x_max = std::log(options.max_modulus);
  const double gold = (3.0 - std::sqrt(5.0)) / 2.0;  // 0.381966
  const double grow = 1.0 / gold - 1.0;              // 1.618: bracket widening factor
  const double tol = std::log1p(options.tolerance);

  // bracket a < b < c with S(b) ≤ S(a), S(b) ≤ S(c), widening toward the lower side
  double a = std::log(options.lower);
  double c = std::log(options.upper);
  double b = a + (1.0 - gold) * (c - a);
  double fa = cost(a);
  double fb = cost(b);
  double fc = cost(c);
  ModulusFitStatus status = ModulusFitStatus::kConverged;
  bool stopped = false;
  while (!stopped && !(fb <= fa && fb <= fc)) {
    if (result.evaluations >= options.max_evaluations) {
      status = ModulusFitStatus::kMaxEvaluations;
      stopped = true;
      break;
    }
    if (fa < fb) {
      // minimum below a: move down
      if (a <= x_min) {
        status = ModulusFitStatus::kAtLimit;
        stopped = true;
        break;
      }
      c = b;
      fc = fb;
      b = a;
      fb = fa;
      a = std::max(x_min, b - grow * (c - b));
      fa = cost(a);
    } else {
      if (c >= x_max) {
        status = ModulusFitStatus::kAtLimit;
        stopped = true;
        break;
      }
      a = b;
      fa = fb;
      b = c;
      fb = fc;
      c = std::min(x_max, b + grow * (b - a));
      fc = cost(c);
    }
  }
  // golden-section search inside the bracket
  while (!stopped && c - a > tol) {
    if (result.evaluations >= options.max_evaluations) {
      status = ModulusFitStatus::kMaxEvaluations;
      break;
    }
    const bool right = (c - b) > (b - a);
    const double x = right ? b + gold * (c - b) : b - gold * (b - a);
    const double fx = cost(x);
    if (fx < fb) {
      if (right) {
        a = b;
        fa = fb;
      } else {
        c = b;
        fc = fb;
      }
      b = x;
      fb = fx;
    } else if (right) {
      c = x;
      fc = fx;
    } else {
      a = x;
      fa = fx;
    }
  }
  // the best evaluation seen
  double best_x = b;
  double best_s = fb;
  for (const auto& [x, s] : {std::pair{a, fa}, std::pair{b, fb}, std::pair{c, fc}}) {
    if (s < best_s) {
      best_x = x;
      best_s = s;
    }
  }
  result.modulus = std::exp(best_x);
  if (!std::isfinite(best_s)) {
    result.status = ModulusFitStatus::kModelFailed;
    result.message = "the model failed at every evaluated modulus";
    return result;
  }
  result.status = status;
  const std::vector<double>& m = areas_at.at(best_x);
  result.model_areas = m;
  const double n = static_cast<double>(m.size());
  result.rms_log_residual = std::sqrt(best_s / n);
  result.within_goal = true;
  for (std::size_t k = 0; k < m.size(); ++k) {
    const double r = m[k] / data.areas[k] - 1.0;
    result.relative_residuals.push_back(r);
    result.max_relative_residual = std::max(result.max_relative_residual, std::abs(r));
    if (std::abs(r) > options.goal) result.within_goal = false;
  }
  switch (status) {
    case ModulusFitStatus::kConverged:
      result.message = fmt::format("converged: E = {:.4g} Pa after {} evaluations",
                                   result.modulus, result.evaluations);
      break;
    case ModulusFitStatus::kAtLimit:
      result.message = fmt::format("the least-squares modulus lies at the limit {:.4g} Pa",
                                   result.modulus);
      break;
    default:
      result.message = fmt::format("stopped after {} evaluations (bracket {:.4g}–{:.4g} Pa)",
                                   result.evaluations, std::exp(a), std::exp(c));
      break;
  }
  return result;
}

}  // namespace softgrasp::fem
