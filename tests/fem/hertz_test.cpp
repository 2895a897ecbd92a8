#include "softgrasp/fem/hertz.hpp"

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

TEST(FemHertz, RejectsBadInput) {
  testing::expect_invalid([] { hertz_sphere_on_plane(0.0, 1e6, 0.3, 1.0); }, {"radius", "got 0"});
  testing::expect_invalid([] { hertz_sphere_on_plane(0.01, 1e6, 0.3, -1.0); }, {"force", "-1"});
  testing::expect_invalid([] { hertz_sphere_on_plane(0.01, 1e6, 0.6, 1.0); }, {"poissons_ratio"});
}

}  // namespace
}  // namespace softgrasp::fem
