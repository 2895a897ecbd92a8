// Radial pressure profile and its paraboloid / Hertz fits (pressure_profile.hpp).
#include "softgrasp/fem/tissue/pressure_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "fem/fem_test_meshes.hpp"

namespace softgrasp::fem {
namespace {

double shape_value(PressureShape s, double r, double a) {
  if (r >= a) return 0.0;
  const double t = 1.0 - r * r / (a * a);
  return s == PressureShape::kHertz ? std::sqrt(t) : t;
}

// Midpoint rule of ∫ shape 2πr dr / ring area with 2e5 panels: error O(h²) ≈ 1e-11, except at
// the Hertz edge where √ has an infinite slope (error ~ h^{3/2} ≈ 1e-8): checked to 1e-7.
double numeric_ring_average(PressureShape s, double r0, double r1, double a) {
  const int n = 200000;
  const double h = (r1 - r0) / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = r0 + (i + 0.5) * h;
    sum += shape_value(s, r, a) * 2.0 * r * h;
  }
  return sum / (r1 * r1 - r0 * r0);
}

TEST(FemPressureProfile, RingAverageIsTheExactAreaAverage) {
  const double a = 2e-3;
  for (PressureShape s : {PressureShape::kParaboloid, PressureShape::kHertz}) {
    SCOPED_TRACE(to_string(s));
    for (auto [r0, r1] : {std::pair{0.0, 0.5e-3}, std::pair{0.5e-3, 1.5e-3},
                          std::pair{1.5e-3, 2.5e-3}, std::pair{2.5e-3, 3e-3}}) {
      EXPECT_NEAR(ring_average(s, r0, r1, a), numeric_ring_average(s, r0, r1, a), 1e-7);
    }
    // the whole disc: paraboloid mean 1/2, Hertz mean 2/3 (force π p0 a²/2, 2π p0 a²/3)
    EXPECT_NEAR(ring_average(s, 0.0, a, a), s == PressureShape::kHertz ? 2.0 / 3.0 : 0.5, 1e-15);
  }
  EXPECT_STREQ(to_string(PressureShape::kParaboloid), "paraboloid");
  EXPECT_STREQ(to_string(PressureShape::kHertz), "hertz");
}

// 440 nodes at the mid-radii of thin rings (Δ = a/400) over 1.1 a, each carrying its ring's exact
// force: the cumulative fit must recover a and p0 and pick the right shape. The node-centred
// cumulative C_i differs from C(r_i) by O(Δ²) in the smooth part and O(Δ^{3/2}) at Hertz's edge,
// so a to ~1e-4 and p0 to ~2e-4; the rings' pressures match the fitted ring model likewise.
void expect_recovers(PressureShape shape) {
  const double a = 2e-3;
  const double p0 = 3.0e4;
  const int rings = 8;
  const double outer = 1.1 * a;
  const int n = 440;
  std::vector<double> radius;
  std::vector<double> force;
  for (int k = 0; k < n; ++k) {
    const double r0 = outer * k / n;
    const double r1 = outer * (k + 1) / n;
    radius.push_back(0.5 * (r0 + r1));
    force.push_back(p0 * ring_average(shape, r0, r1, a) * std::numbers::pi * (r1 * r1 - r0 * r0));
  }
  const PressureProfile p = compute_pressure_profile(radius, force, outer, rings);
  ASSERT_EQ(p.ring_pressure.size(), static_cast<std::size_t>(rings));
  const PressureShapeFit& fit = shape == PressureShape::kHertz ? p.hertz : p.paraboloid;
  const PressureShapeFit& other = shape == PressureShape::kHertz ? p.paraboloid : p.hertz;
  EXPECT_EQ(p.better, shape);
  EXPECT_EQ(fit.shape, shape);
  EXPECT_NEAR(fit.contact_radius / a, 1.0, 1e-3);
  EXPECT_NEAR(fit.peak_pressure / p0, 1.0, 2e-3);
  EXPECT_LT(fit.residual, 1e-3);
  ASSERT_EQ(fit.ring_model.size(), static_cast<std::size_t>(rings));
  for (int k = 0; k < rings; ++k) {
    EXPECT_NEAR(fit.ring_model[static_cast<std::size_t>(k)],
                p.ring_pressure[static_cast<std::size_t>(k)], 5e-3 * p0);
  }
  // the other shape misses visibly (their cumulative curves differ by up to 0.09 F)
  EXPECT_GT(other.residual, 5 * fit.residual);
  EXPECT_GT(other.residual, 0.005);
  std::printf("%s: fitted a %.6f mm, p0 %.1f Pa, residual %.2e; other %.2e\n", to_string(shape),
              1e3 * fit.contact_radius, fit.peak_pressure, fit.residual, other.residual);
}

TEST(FemPressureProfile, CumulativeFractionClosedForms) {
  const double a = 1.0;
  EXPECT_EQ(cumulative_fraction(PressureShape::kHertz, 0.0, a), 0.0);
  EXPECT_EQ(cumulative_fraction(PressureShape::kHertz, 1.2, a), 1.0);
  // C(r) = ∫0^r p 2πr dr / F: compare with the ring average over [0, r] times its area share
  for (PressureShape s : {PressureShape::kParaboloid, PressureShape::kHertz}) {
    const double mean = s == PressureShape::kHertz ? 2.0 / 3.0 : 0.5;
    for (double r : {0.2, 0.5, 0.9}) {
      EXPECT_NEAR(cumulative_fraction(s, r, a), ring_average(s, 0.0, r, a) * r * r / mean, 1e-14);
    }
  }
}

TEST(FemPressureProfile, RecoversAParaboloid) { expect_recovers(PressureShape::kParaboloid); }
TEST(FemPressureProfile, RecoversHertz) { expect_recovers(PressureShape::kHertz); }

TEST(FemPressureProfile, ForcesBeyondTheOuterRadiusGoIntoTheLastRing) {
  const PressureProfile p = compute_pressure_profile({0.0, 5e-3}, {1.0, 2.0}, 1e-3, 2);
  EXPECT_NEAR(p.ring_pressure[0], 1.0 / (std::numbers::pi * 0.25e-6), 1e-6);
  EXPECT_NEAR(p.ring_pressure[1], 2.0 / (std::numbers::pi * 0.75e-6), 1e-6);
}

TEST(FemPressureProfile, Rejections) {
  using testing::expect_invalid;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_invalid([] { compute_pressure_profile({0.0}, {1.0, 2.0}, 1e-3, 4); },
                 {"1 radii but 2 forces"});
  expect_invalid([] { compute_pressure_profile({0.0}, {1.0}, 1e-3, 1); }, {"rings", "1"});
  expect_invalid([] { compute_pressure_profile({0.0}, {1.0}, 0.0, 4); }, {"outer_radius", "0"});
  expect_invalid([&] { compute_pressure_profile({0.0}, {1.0}, nan, 4); }, {"outer_radius"});
  expect_invalid([] { compute_pressure_profile({-1e-3}, {1.0}, 1e-3, 4); },
                 {"radius[0]", "-0.001"});
  expect_invalid([&] { compute_pressure_profile({nan}, {1.0}, 1e-3, 4); }, {"radius[0]"});
  expect_invalid([] { compute_pressure_profile({0.0, 0.0}, {1.0, -2.0}, 1e-3, 4); },
                 {"force[1]", "-2"});
  expect_invalid([] { compute_pressure_profile({0.0}, {0.0}, 1e-3, 4); }, {"no contact force"});
  expect_invalid([] { compute_pressure_profile({}, {}, 1e-3, 4); }, {"no contact force"});
}

}  // namespace
}  // namespace softgrasp::fem
