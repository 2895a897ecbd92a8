// The press experiment (tissue_press.hpp): Hertz on a hemisphere at small load with the
// default locking-free element at ν = 0.499, force balance, volume change, the pressure
// profile's shape, the side bulge of nearly incompressible tissue, status and rejections.
#include "softgrasp/fem/tissue/tissue_press.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

constexpr double kRadius = 0.01;   // R = 10 mm
constexpr double kYoungs = 1.0e6;  // E = 1 MPa
constexpr double kForce = 0.05;    // a/R ≈ 0.066: small strain
constexpr double kMu = 0.5;
const Vec3 kPole(0, 0, -kRadius);  // the hemisphere's pad point; its outward normal is −z

// The hemisphere graded for the Hertz radius at ν, 3 elements across it (the locking test's
// mesh, ≈ 2.3k nodes).
TetMesh hertz_mesh(double nu) {
  SphereFingertipOptions o;
  o.radius = kRadius;
  o.contact_radius = hertz_sphere_on_plane(kRadius, kYoungs, nu, kForce).contact_radius;
  o.elements_across_contact = 3.0;
  o.growth = 0.6;
  return make_sphere_fingertip(o);
}

// A coarse hemisphere (≈ 1.5 mm elements at the pole) for the cheap checks.
TetMesh coarse_mesh() {
  SphereFingertipOptions o;
  o.radius = kRadius;
  o.contact_radius = 1.5e-3;
  o.elements_across_contact = 1.5;
  o.growth = 1.0;
  return make_sphere_fingertip(o);
}

TEST(FemTissuePress, HertzAtSmallLoadWithTheDefaultElement) {
  const double nu = 0.499;
  const TetMesh mesh = hertz_mesh(nu);
  const HertzContact h = hertz_sphere_on_plane(kRadius, kYoungs, nu, kForce);
  TissuePressOptions o;
  o.forces = {kForce};
  o.material = {kYoungs, nu};
  o.friction_coefficient = kMu;
  o.keep_solutions = true;
  const TissuePress press = press_tissue(mesh, kPole, -Vec3::UnitZ(), o);
  ASSERT_EQ(press.points.size(), 1u);
  ASSERT_EQ(press.solutions.size(), 1u);
  ASSERT_TRUE(press.all_converged());
  const TissuePressPoint& p = press.points[0];
  const double cap = std::numbers::pi * h.approach * h.approach * kRadius;  // π δ_H² R
  std::printf(
      "%ld nodes, %d contact nodes, %d it: a %+.2f %%, e_z %+.2f %%, delta %+.2f %%, dV/V_cap "
      "%+.4f, bulge %.3g um, profile paraboloid %.3f (a %.3f mm) hertz %.3f (a %.3f mm), %.1f s\n",
      static_cast<long>(mesh.num_nodes()), p.contact_nodes, p.iterations,
      100 * (p.contact_radius / h.contact_radius - 1), 100 * (p.e_z / h.e_z - 1),
      100 * (p.approach / h.approach - 1), p.volume_change / cap, 1e6 * p.side_bulge,
      p.profile.paraboloid.residual, 1e3 * p.profile.paraboloid.contact_radius,
      p.profile.hertz.residual, 1e3 * p.profile.hertz.contact_radius, p.solve_seconds);
  EXPECT_EQ(p.element, ElementKind::kAveragedNodalPressure);
  // measured −1.3 % (a) and −2.0 % (e_z): the plateau of this mesh family at any ν
  // (docs/fem.md); 3 % is the target
  EXPECT_NEAR(p.contact_radius / h.contact_radius, 1.0, 0.03);
  EXPECT_NEAR(p.e_z / h.e_z, 1.0, 0.03);
  EXPECT_NEAR(p.contact_area, std::numbers::pi * p.contact_radius * p.contact_radius, 1e-15);
  // δ: 4–7 % below the half-space value, the fixed flat face (docs/fem.md); checked in [−10, 0] %
  EXPECT_LT(p.approach, h.approach);
  EXPECT_GT(p.approach, 0.9 * h.approach);
  // Σλ = F: the solver's prescribed-force condition, to its 1e-9 tolerance
  EXPECT_LT(p.force_balance, 1e-9);
  EXPECT_NEAR(press.solutions[0].traction.sum(), kForce, 1e-9 * kForce);
  // nearly incompressible: measured ΔV = −0.027 V_cap (the volume the plane sweeps into the
  // undeformed ball); ν = 0.3 gives −4.7 V_cap (docs/fem.md), so 5 % of V_cap is "small"
  EXPECT_LT(std::abs(p.volume_change), 0.05 * cap);
  EXPECT_NEAR(p.relative_volume_change, p.volume_change / mesh.volume(), 1e-18);
  // the plane: tangent at the pole, outward normal +z (from the object toward the finger)
  EXPECT_NEAR((press.plane.normal - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  // the radial profile: Hertz's shape fits better than the paraboloid, with a near the patch's
  ASSERT_FALSE(p.profile.ring_pressure.empty());
  EXPECT_EQ(p.profile.better, PressureShape::kHertz);
  EXPECT_NEAR(p.profile.hertz.contact_radius / h.contact_radius, 1.0, 0.1);
}

TEST(FemTissuePress, NearlyIncompressibleTissueBulgesAtTheSides) {
  // a large load on the coarse hemisphere (E = 0.1 MPa, 0.5 N: Hertz a/R ≈ 0.3): at ν = 0.49 the tissue pushed
  // out of the patch moves outward beside it; at ν = 0.3 it is compressed instead (ν = 0.499
  // at this strain on this coarse mesh makes the ANP tangent indefinite: factorization_failed)
  const TetMesh mesh = coarse_mesh();
  double bulge[2] = {0, 0};
  double volume[2] = {0, 0};
  int k = 0;
  for (double nu : {0.3, 0.49}) {
    TissuePressOptions o;
    o.forces = {0.5};
    o.material = {0.1e6, nu};
    o.load_step_force = 0.1;
    const TissuePressPoint p = press_tissue(mesh, kPole, -Vec3::UnitZ(), o).points[0];
    ASSERT_EQ(p.status, SolveStatus::kConverged) << to_string(p.status);
    std::printf("nu %.3f: a %.3f mm, delta %.3f mm, bulge %.4f mm (node %d), dV/V %.2e\n", nu,
                1e3 * p.contact_radius, 1e3 * p.approach, 1e3 * p.side_bulge, p.side_bulge_node,
                p.relative_volume_change);
    bulge[k] = p.side_bulge;
    volume[k] = p.relative_volume_change;
    ++k;
  }
  EXPECT_GT(bulge[1], 0.0);
  EXPECT_GT(bulge[1], bulge[0]);
  EXPECT_LT(std::abs(volume[1]), 0.1 * std::abs(volume[0]));
}

// A sweep warm-starts each larger force from the previous converged one: the same solutions as
// forces pressed from rest (the Newton tolerance 1e-9 F on the force residual; 1e-6 relative on
// the derived measures leaves room for the two paths' last iterates and the interpolated patch
// edge), the same contact sets, in fewer Newton iterations over the sweep.
TEST(FemTissuePress, WarmStartedSweepEqualsPressesFromRest) {
  const TetMesh mesh = coarse_mesh();
  TissuePressOptions o;
  o.forces = {0.1, 0.2, 0.3};
  o.material = {0.1e6, 0.49};
  o.load_step_force = 0.1;
  o.warm_start = false;
  const TissuePress cold = press_tissue(mesh, kPole, -Vec3::UnitZ(), o);
  o.warm_start = true;
  const TissuePress warm = press_tissue(mesh, kPole, -Vec3::UnitZ(), o);
  ASSERT_TRUE(cold.all_converged());
  ASSERT_TRUE(warm.all_converged());
  int cold_iterations = 0;
  int warm_iterations = 0;
  for (std::size_t k = 0; k < o.forces.size(); ++k) {
    const TissuePressPoint& c = cold.points[k];
    const TissuePressPoint& w = warm.points[k];
    EXPECT_EQ(w.contact_nodes, c.contact_nodes) << k;
    EXPECT_NEAR(w.approach, c.approach, 1e-6 * c.approach) << k;
    EXPECT_NEAR(w.contact_area, c.contact_area, 1e-6 * c.contact_area) << k;
    EXPECT_NEAR(w.max_torque, c.max_torque, 1e-6 * c.max_torque) << k;
    EXPECT_NEAR(w.volume_change, c.volume_change, 1e-6 * std::abs(c.volume_change)) << k;
    cold_iterations += c.iterations;
    warm_iterations += w.iterations;
  }
  // the first force is pressed from rest either way
  EXPECT_EQ(warm.points[0].iterations, cold.points[0].iterations);
  std::printf("iterations over the sweep: from rest %d, warm-started %d\n", cold_iterations,
              warm_iterations);
  EXPECT_LT(warm_iterations, cold_iterations);
}

TEST(FemTissuePress, NonConvergenceIsAStatusWithAResidual) {
  const TetMesh mesh = coarse_mesh();
  TissuePressOptions o;
  o.forces = {0.5, 1.0};
  o.material = {0.1e6, 0.49};
  o.max_iterations = 1;
  o.load_step_force = 10.0;
  std::size_t calls = 0;
  o.progress = [&calls](std::size_t i, const TissuePressPoint&) { EXPECT_EQ(i, calls++); };
  const TissuePress press = press_tissue(mesh, kPole, -Vec3::UnitZ(), o);
  EXPECT_EQ(calls, 2u);
  EXPECT_FALSE(press.all_converged());
  for (const TissuePressPoint& p : press.points) {
    EXPECT_NE(p.status, SolveStatus::kConverged);
    EXPECT_GT(p.residual, 0.0);
    EXPECT_EQ(p.contact_area, 0.0);
    EXPECT_EQ(p.approach, 0.0);
    EXPECT_TRUE(p.profile.ring_pressure.empty());
  }
  EXPECT_TRUE(press.solutions.empty());
}

TEST(FemTissuePress, Rejections) {
  using testing::expect_invalid;
  const TetMesh mesh = testing::unit_cube();
  const Vec3 n = -Vec3::UnitZ();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto with = [](auto change) {
    TissuePressOptions o;
    change(o);
    return o;
  };
  expect_invalid([&] { press_tissue(mesh, kPole, n, with([](auto& o) { o.forces = {}; })); },
                 {"forces", "empty"});
  expect_invalid(
      [&] { press_tissue(mesh, kPole, n, with([](auto& o) { o.forces = {1.0, -2.0}; })); },
      {"forces[1]", "-2"});
  expect_invalid(
      [&] { press_tissue(mesh, kPole, n, with([&](auto& o) { o.forces = {nan}; })); },
      {"forces[0]"});
  expect_invalid([&] { press_tissue(mesh, kPole, Vec3::Zero()); }, {"pad_normal", "non-zero"});
  expect_invalid([&] { press_tissue(mesh, Vec3(nan, 0, 0), n); }, {"pad_point", "finite"});
  expect_invalid(
      [&] { press_tissue(mesh, kPole, n, with([](auto& o) { o.load_step_force = 0.0; })); },
      {"load_step_force", "0"});
  expect_invalid(
      [&] { press_tissue(mesh, kPole, n, with([](auto& o) { o.profile_rings = 1; })); },
      {"profile_rings", "1"});
  expect_invalid(
      [&] { press_tissue(mesh, kPole, n, with([](auto& o) { o.bulge_zone_factor = 0.5; })); },
      {"bulge_zone_factor", "0.5"});
  // what the Newton solver rejects: its material check, its tolerance range
  expect_invalid(
      [&] { press_tissue(mesh, kPole, n, with([](auto& o) { o.material = {0.1e6, 0.5}; })); },
      {"0.5"});
  expect_invalid(
      [&] { press_tissue(mesh, kPole, n, with([](auto& o) { o.tolerance = 0.5; })); },
      {"tolerance"});
}

}  // namespace
}  // namespace softgrasp::fem
