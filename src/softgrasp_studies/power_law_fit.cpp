#include "softgrasp/studies/power_law_fit.hpp"

#include <cmath>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::studies {

PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) {
    throw InvalidInput(fmt::format("fit_power_law: need >= 2 points with x and y, got {} and {}",
                                   x.size(), y.size()));
  }
  const double n = static_cast<double>(x.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0.0) || !(y[i] > 0.0)) {
      throw InvalidInput(fmt::format("fit_power_law: point {} is not positive ({}, {})", i, x[i],
                                     y[i]));
    }
    mx += std::log(x[i]) / n;
    my += std::log(y[i]) / n;
  }
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = std::log(x[i]) - mx;
    sxx += dx * dx;
    sxy += dx * (std::log(y[i]) - my);
  }
  if (!(sxx > 0.0)) throw InvalidInput("fit_power_law: need at least 2 distinct x");
  PowerLawFit fit;
  fit.exponent = sxy / sxx;
  const double log_c = my - fit.exponent * mx;
  fit.coefficient = std::exp(log_c);
  double ss = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = std::log(y[i]) - log_c - fit.exponent * std::log(x[i]);
    ss += e * e;
  }
  fit.rms_residual = std::sqrt(ss / n);
  return fit;
}

}  // namespace softgrasp::studies
