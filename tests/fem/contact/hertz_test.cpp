#include "softgrasp/fem/contact/hertz.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fem/fem_test_meshes.hpp"

namespace softgrasp::fem {
namespace {

TEST(FemHertz, ClosedForms) {
  const double R = 0.01, E = 1e6, nu = 0.3, F = 0.5;
  const HertzContact h = hertz_sphere_on_plane(R, E, nu, F);
  const double e_star = E / (1 - nu * nu);
  EXPECT_NEAR(std::pow(h.contact_radius, 3), 3 * F * R / (4 * e_star), 1e-20);
  EXPECT_NEAR(h.approach, h.contact_radius * h.contact_radius / R, 1e-18);
  // the pressure p0 √(1 − r²/a²) integrates to F
  EXPECT_NEAR(h.peak_pressure * 2.0 / 3.0 * std::numbers::pi * h.contact_radius * h.contact_radius,
              F, 1e-12);
  EXPECT_NEAR(h.e_z, 3 * std::numbers::pi / 16 * h.contact_radius, 1e-15);
  EXPECT_NEAR(h.max_torque_per_mu, h.e_z * F, 1e-15);
}

TEST(FemHertz, EllipticalReducesToCircularAndSatisfiesBothCurvatureRelations) {
  const double E = 1e6, nu = 0.3, F = 0.03;
  const double e_star = E / (1 - nu * nu);
  // R1 = R2: the circular solution
  const HertzContact c = hertz_sphere_on_plane(0.005, E, nu, F);
  const HertzEllipticalContact same = hertz_elliptical(0.005, 0.005, E, nu, F);
  EXPECT_DOUBLE_EQ(same.semi_axis_1, c.contact_radius);
  EXPECT_DOUBLE_EQ(same.semi_axis_2, c.contact_radius);
  // nearly circular: continuous with it (the elliptic branch, e² ~ 1e-5)
  const HertzEllipticalContact near = hertz_elliptical(0.005 * (1 + 1e-5), 0.005, E, nu, F);
  EXPECT_NEAR(near.equivalent_radius / c.contact_radius, 1.0, 1e-5);
  EXPECT_NEAR(near.approach / c.approach, 1.0, 1e-5);
  // a cylinder (R2' = 10 mm, axis along x) on a 10 mm sphere: R1 = 10 mm along the axis,
  // R2 = 5 mm across; the patch is longer along the axis
  const double R1 = 0.01, R2 = 0.005;
  const HertzEllipticalContact h = hertz_elliptical(R1, R2, E, nu, F);
  ASSERT_GT(h.semi_axis_1, h.semi_axis_2);
  const double a = h.semi_axis_1, b = h.semi_axis_2, e2 = 1 - b * b / (a * a);
  EXPECT_NEAR(h.eccentricity * h.eccentricity, e2, 1e-12);
  const double K = std::comp_ellint_1(std::sqrt(e2)), Ee = std::comp_ellint_2(std::sqrt(e2));
  // Johnson (3.71): the Hertz pressure's surface displacement δ − A x² − B y² inside the
  // ellipse, A = p0 b (K − E)/(E* e² a²), B = p0 b ((a/b)² E − K)/(E* e² a²), δ = p0 b K / E*
  const double p0 = h.peak_pressure;
  EXPECT_NEAR(p0 * b * (K - Ee) / (e_star * e2 * a * a), 1 / (2 * R1), 1e-9 / R1);
  EXPECT_NEAR(p0 * b * (a * a / (b * b) * Ee - K) / (e_star * e2 * a * a), 1 / (2 * R2), 1e-9 / R2);
  EXPECT_NEAR(h.approach, p0 * b * K / e_star, 1e-15);
  EXPECT_NEAR(p0 * 2.0 / 3.0 * std::numbers::pi * a * b, F, 1e-12 * F);
  // the common approximation a/b ≈ (R1/R2)^(2/3) holds to a few % at this ratio
  EXPECT_NEAR(a / b, std::pow(R1 / R2, 2.0 / 3.0), 0.05 * a / b);
  // swapping the radii swaps the axes
  const HertzEllipticalContact swapped = hertz_elliptical(R2, R1, E, nu, F);
  EXPECT_DOUBLE_EQ(swapped.semi_axis_1, h.semi_axis_2);
  EXPECT_DOUBLE_EQ(swapped.semi_axis_2, h.semi_axis_1);
  testing::expect_invalid([] { hertz_elliptical(0.01, -1.0, 1e6, 0.3, 1.0); }, {"radii", "-1"});
  testing::expect_invalid([] { hertz_elliptical(0.01, 0.01, 1e6, 0.3, -2.0); }, {"force", "-2"});
}

TEST(FemHertz, RejectsBadInput) {
  testing::expect_invalid([] { hertz_sphere_on_plane(0.0, 1e6, 0.3, 1.0); }, {"radius", "got 0"});
  testing::expect_invalid([] { hertz_sphere_on_plane(0.01, 1e6, 0.3, -1.0); }, {"force", "-1"});
  testing::expect_invalid([] { hertz_sphere_on_plane(0.01, 1e6, 0.6, 1.0); }, {"poissons_ratio"});
}

}  // namespace
}  // namespace softgrasp::fem
