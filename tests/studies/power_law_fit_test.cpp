#include "softgrasp/studies/power_law_fit.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::studies {
namespace {

// y = 3e-3 · x^{1/3} exactly: the fit returns c and p to round-off (1e-12 relative: a few
// ulps of the logs summed over 4 points).
TEST(PowerLawFit, ExactOnAPowerLaw) {
  const std::vector<double> x = {0.5, 1.0, 2.0, 4.0};
  std::vector<double> y;
  for (double v : x) y.push_back(3e-3 * std::pow(v, 1.0 / 3.0));
  const PowerLawFit fit = fit_power_law(x, y);
  EXPECT_NEAR(fit.exponent, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(fit.coefficient, 3e-3, 1e-15);
  EXPECT_LT(fit.rms_residual, 1e-12);
  EXPECT_THROW(fit_power_law({1.0, 1.0}, {1.0, 2.0}), InvalidInput);
  EXPECT_THROW(fit_power_law({1.0, 2.0}, {1.0, 0.0}), InvalidInput);
  EXPECT_THROW(fit_power_law({1.0}, {1.0}), InvalidInput);
}

}  // namespace
}  // namespace softgrasp::studies
