#include "softgrasp/fem/contact/plane_contact.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/friction/friction_coupled.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

using testing::expect_invalid;

constexpr double kRadius = 0.01;  // R = 10 mm
const ElasticMaterial kMaterial{1.0e6, 0.3};

RigidPlane plane_below_pole() {
  RigidPlane p;
  p.point = Vec3(0, 0, -kRadius);
  p.normal = Vec3::UnitZ();
  return p;
}

// Hemisphere graded for the Hertz contact radius at `force`.
TetMesh hertz_mesh(double force, double elements_across = 7.0) {
  SphereFingertipOptions o;
  o.radius = kRadius;
  o.contact_radius =
      hertz_sphere_on_plane(kRadius, kMaterial.youngs_modulus, kMaterial.poissons_ratio, force)
          .contact_radius;
  o.elements_across_contact = elements_across;
  return make_sphere_fingertip(o);
}

// Complementarity and balance checks every converged solution must pass.
void expect_exact_contact(const PlaneContactResult& r, const LinearContactSolver& solver,
                          double force) {
  ASSERT_EQ(r.status, SolveStatus::kConverged) << to_string(r.status);
  // Σλ = F is one equation of the condensed system: round-off only
  EXPECT_NEAR(r.traction.sum(), force, 1e-12 * force);
  EXPECT_NEAR(r.patch.normal_force, force, 1e-12 * force);
  EXPECT_LT(r.residual, 1e-9);
  EXPECT_LT(r.equilibrium_residual, 1e-8);
  const double delta = std::abs(r.approach);
  for (int i : solver.mesh().boundary_nodes()) {
    if (solver.mesh().is_fixed(i)) continue;
    // no penetration, tractions push only, and traction only where the gap is closed; the gap
    // tolerance is round-off of the condensed solve relative to the approach
    EXPECT_GE(r.gap(i), -1e-9 * delta) << "node " << i;
    EXPECT_GE(r.traction(i), 0.0) << "node " << i;
    if (r.traction(i) > 0.0) {
      EXPECT_LE(std::abs(r.gap(i)), 1e-9 * delta) << "node " << i;
    }
    EXPECT_EQ(r.in_contact[static_cast<std::size_t>(i)] != 0, r.traction(i) > 0.0) << i;
  }
}

TEST(FemPlaneContact, HertzSphereOnPlaneAtSmallLoad) {
  // a/R = 0.07: small strain, Hertz applies to about (a/R)² (REFERENCES §3)
  const double force = 0.05;
  const double mu = 0.5;
  const HertzContact hertz =
      hertz_sphere_on_plane(kRadius, kMaterial.youngs_modulus, kMaterial.poissons_ratio, force);
  LinearContactSolver solver(hertz_mesh(force), kMaterial);
  PlaneContactOptions options;
  options.normal_force = force;
  options.friction_coefficient = mu;
  const PlaneContactResult r = solver.solve(plane_below_pole(), options);
  expect_exact_contact(r, solver, force);
  const ContactPatch& p = r.patch;
  std::printf(
      "Hertz: %ld nodes, %zu in contact, %d iterations, %d solves, factor %.2f s, solve %.2f s "
      "(%s)\n  a %.4f mm (Hertz %.4f, %+.2f %%), tau_max %+.2f %%, e_z %.4f mm, delta %+.2f %%, "
      "p_peak %+.1f %%\n",
      static_cast<long>(solver.mesh().num_nodes()), p.nodes.size(), r.iterations, r.linear_solves,
      solver.factorization_seconds(), r.solve_seconds, LinearContactSolver::sparse_solver_name(),
      1e3 * p.contact_radius, 1e3 * hertz.contact_radius,
      100 * (p.contact_radius / hertz.contact_radius - 1),
      100 * (p.max_torque / (mu * hertz.max_torque_per_mu) - 1), 1e3 * p.e_z,
      100 * (r.approach / hertz.approach - 1), 100 * (p.peak_pressure / hertz.peak_pressure - 1));
  EXPECT_LT(r.iterations, 20);
  // contact radius from the patch edge located inside elements: measured −1.6 % at 11 surface
  // edges across a (−1.3 % at 16, −1.7 % at 9), a faceting bias that shrinks with refinement;
  // 3 % is the target
  EXPECT_NEAR(p.contact_radius / hertz.contact_radius, 1.0, 0.03);
  // τ_max = μ Σλ|r − COP| against (3π/16) μ F a: measured −1.7 %
  EXPECT_NEAR(p.max_torque / (mu * hertz.max_torque_per_mu), 1.0, 0.03);
  EXPECT_NEAR(p.e_z, p.max_torque / (mu * force), 1e-15);
  EXPECT_NEAR(p.torsional_friction, mu * p.e_z, 1e-15);
  // Hertz's δ is the approach of points at infinity; here the flat face at distance ≈ R is
  // fixed, which removes the far-field Boussinesq displacement there: between
  // F(1−ν²)/(πER) (surface, at the rim) and F(3−2ν)(1+ν)/(2πER) (on the axis, depth R), i.e.
  // 3–5 % of δ at this load (REFERENCES §3). Measured: −4.9 % (inside); 1 % slack for faceting.
  const double nu = kMaterial.poissons_ratio;
  const double far = force / (kMaterial.youngs_modulus * kRadius);
  const double low = hertz.approach - (3 - 2 * nu) * (1 + nu) / (2 * std::numbers::pi) * far;
  const double high = hertz.approach - (1 - nu * nu) / std::numbers::pi * far;
  EXPECT_GT(r.approach, low - 0.01 * hertz.approach);
  EXPECT_LT(r.approach, high + 0.01 * hertz.approach);
  // nodal pressure λ/A is noisy (REFERENCES §4: 15–25 %)
  EXPECT_NEAR(p.peak_pressure / hertz.peak_pressure, 1.0, 0.25);
  // the COP sits on the axis (the mesh is symmetric up to its Kuhn diagonals)
  EXPECT_LT(std::hypot(p.pressure_center.x(), p.pressure_center.y()), 0.02 * hertz.contact_radius);
  EXPECT_NEAR(p.pressure_center.z(), -kRadius + r.approach, 1e-12);
  // the convex boundary encloses the patch nodes and lies near the Hertz circle
  ASSERT_GE(p.hull_nodes.size(), 8U);
  for (Eigen::Index h = 0; h < p.hull_plane.rows(); ++h) {
    const double radius = p.hull_plane.row(h).norm();
    EXPECT_GT(radius, 0.8 * hertz.contact_radius);
    EXPECT_LT(radius, 1.05 * hertz.contact_radius);
  }
  // the plane frame is right-handed about n = −m (REFERENCES §1)
  EXPECT_NEAR(p.tangent1.cross(p.tangent2).dot(-Vec3::UnitZ()), 1.0, 1e-15);
}

TEST(FemPlaneContact, EzGrowsLikeCubeRootOfForce) {
  // forces in the ratio 1.4³ give contact radii, and so e_z = 3πa/16, in the ratio 1.4
  const double f1 = 0.02;
  const double f2 = f1 * 1.4 * 1.4 * 1.4;
  LinearContactSolver solver(hertz_mesh(f2), kMaterial);
  PlaneContactOptions options;
  options.friction_coefficient = 1.0;
  options.normal_force = f1;
  const PlaneContactResult r1 = solver.solve(plane_below_pole(), options);
  options.normal_force = f2;
  const PlaneContactResult r2 = solver.solve(plane_below_pole(), options);
  expect_exact_contact(r1, solver, f1);
  expect_exact_contact(r2, solver, f2);
  std::printf(
      "e_z %.5f mm at %.3f N, %.5f mm at %.3f N: ratio %.4f (Hertz 1.4); second solve "
      "%d new columns for %zu contact nodes\n",
      1e3 * r1.patch.e_z, f1, 1e3 * r2.patch.e_z, f2, r2.patch.e_z / r1.patch.e_z, r2.linear_solves,
      r2.patch.nodes.size());
  // both radii carry the same faceting bias (−1 to −2 %), which cancels in the ratio
  EXPECT_NEAR(r2.patch.e_z / r1.patch.e_z, 1.4, 0.03 * 1.4);
  for (const auto* r : {&r1, &r2}) {
    const double force = r->patch.normal_force;
    const HertzContact h =
        hertz_sphere_on_plane(kRadius, kMaterial.youngs_modulus, kMaterial.poissons_ratio, force);
    EXPECT_NEAR(r->patch.e_z / h.e_z, 1.0, 0.03) << force;
  }
  // the cached flexibility columns of the first solve are reused by the second
  EXPECT_LT(static_cast<std::size_t>(r2.linear_solves), r2.patch.nodes.size() + 100);
}

TEST(FemPlaneContact, PlaneOffsetOnlyShiftsTheApproach) {
  const TetMesh mesh = hertz_mesh(0.5, 2.0);
  LinearContactSolver solver(mesh, kMaterial);
  PlaneContactOptions options;
  options.normal_force = 0.5;
  const PlaneContactResult a = solver.solve(plane_below_pole(), options);
  RigidPlane lower = plane_below_pole();
  lower.point.z() -= 0.002;  // 2 mm below the pole: the plane must travel 2 mm further
  const PlaneContactResult b = solver.solve(lower, options);
  ASSERT_EQ(a.status, SolveStatus::kConverged);
  ASSERT_EQ(b.status, SolveStatus::kConverged);
  EXPECT_NEAR(b.approach - a.approach, 0.002, 1e-12);
  EXPECT_EQ(a.patch.nodes, b.patch.nodes);
  EXPECT_NEAR(a.patch.max_torque, b.patch.max_torque, 1e-9 * a.patch.max_torque);
}

TEST(FemPlaneContact, RotatedProblemGivesTheSameContact) {
  // rotate mesh and plane together: a plane of any orientation works and the measures are
  // frame-independent
  const TetMesh mesh = hertz_mesh(0.5, 2.0);
  const Eigen::Matrix3d Q =
      Eigen::AngleAxisd(0.7, Vec3(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  PointMatrix rotated = (mesh.nodes() * Q.transpose()).eval();
  const TetMesh turned(rotated, mesh.tets(), mesh.fixed_nodes());
  PlaneContactOptions options;
  options.normal_force = 0.5;
  LinearContactSolver s1(mesh, kMaterial);
  LinearContactSolver s2(turned, kMaterial);
  const PlaneContactResult a = s1.solve(plane_below_pole(), options);
  RigidPlane plane = plane_below_pole();
  plane.point = Q * plane.point;
  plane.normal = Q * plane.normal * 3.0;  // any length
  const PlaneContactResult b = s2.solve(plane, options);
  ASSERT_EQ(a.status, SolveStatus::kConverged);
  ASSERT_EQ(b.status, SolveStatus::kConverged);
  EXPECT_EQ(a.patch.nodes, b.patch.nodes);
  EXPECT_NEAR(a.approach, b.approach, 1e-9 * a.approach);
  EXPECT_NEAR(a.patch.area, b.patch.area, 1e-8 * a.patch.area);
  EXPECT_NEAR(a.patch.max_torque, b.patch.max_torque, 1e-8 * a.patch.max_torque);
  EXPECT_LT((Q * a.patch.pressure_center - b.patch.pressure_center).norm(), 1e-9 * kRadius);
}

TEST(FemPlaneContact, NonConvergenceIsAStatus) {
  LinearContactSolver solver(hertz_mesh(0.5, 2.0), kMaterial);
  PlaneContactOptions options;
  options.normal_force = 0.5;
  options.max_iterations = 1;
  const PlaneContactResult r = solver.solve(plane_below_pole(), options);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations);
  EXPECT_STREQ(to_string(r.status), "max_iterations");
  EXPECT_TRUE(r.patch.nodes.empty());
  EXPECT_EQ(r.patch.max_torque, 0.0);
}

// Prescribed approach (PlaneContactOptions::approach) and prescribed force are two forms of one
// problem: the approach the force solve finds gives back its force, contact set and tractions
// (1e-9: both are exact active-set solutions of condensed systems; the force one carries δ as an
// unknown, the approach one Σλ as a result). Hertz's F ∝ δ^{3/2} gives the force at 1.5 δ.
TEST(FemPlaneContact, PrescribedApproachGivesBackTheForce) {
  const double force = 0.05;
  LinearContactSolver solver(hertz_mesh(force, 3.0), kMaterial);
  PlaneContactOptions by_force;
  by_force.normal_force = force;
  const PlaneContactResult f = solver.solve(plane_below_pole(), by_force);
  expect_exact_contact(f, solver, force);
  PlaneContactOptions by_approach;
  by_approach.approach = f.approach;
  by_approach.normal_force = -1.0;  // unused when the approach is given
  const PlaneContactResult a = solver.solve(plane_below_pole(), by_approach);
  ASSERT_EQ(a.status, SolveStatus::kConverged);
  // the contact nodes sit on the plane at that approach (the gaps come from the displacement)
  for (int node : a.patch.nodes) EXPECT_LE(std::abs(a.gap(node)), 1e-9 * f.approach) << node;
  EXPECT_NEAR(a.patch.normal_force, force, 1e-9 * force);
  EXPECT_EQ(a.patch.nodes, f.patch.nodes);
  EXPECT_LT((a.traction - f.traction).lpNorm<Eigen::Infinity>(), 1e-9 * force);
  EXPECT_NEAR(a.patch.max_torque, f.patch.max_torque, 1e-9 * f.patch.max_torque);
  expect_exact_contact(a, solver, a.patch.normal_force);
  // deeper: F(1.5 δ) / F(δ) = 1.5^{3/2} for Hertz; the finite body and the mesh move it by a few
  // per cent (the body's compliance adds a part linear in F to δ, which lowers the exponent)
  by_approach.approach = 1.5 * f.approach;
  const PlaneContactResult deeper = solver.solve(plane_below_pole(), by_approach);
  ASSERT_EQ(deeper.status, SolveStatus::kConverged);
  EXPECT_NEAR(deeper.patch.normal_force / force, std::pow(1.5, 1.5), 0.05 * std::pow(1.5, 1.5));
  EXPECT_GT(deeper.patch.nodes.size(), f.patch.nodes.size());
  // an approach that does not reach the finger, or a non-finite one
  by_approach.approach = -1e-6;
  expect_invalid([&] { solver.solve(plane_below_pole(), by_approach); },
                 {"PlaneContactOptions.approach", "-1e-06", "does not reach the finger"});
  by_approach.approach = std::nan("");
  expect_invalid([&] { solver.solve(plane_below_pole(), by_approach); },
                 {"PlaneContactOptions.approach", "finite"});
  // the friction-coupled solve needs the force: a prescribed approach is refused, not ignored
  by_approach.approach = f.approach;
  expect_invalid([&] { solver.solve(plane_below_pole(), by_approach, SlidingFriction{}); },
                 {"PlaneContactOptions.approach", "friction-coupled", "prescribed force"});
}

TEST(FemPlaneContact, RejectsBadInput) {
  expect_invalid([] { LinearContactSolver(testing::unit_cube({}), kMaterial); },
                 {"LinearContactSolver", "no fixed nodes"});
  expect_invalid(
      [] {
        LinearContactSolver(testing::unit_cube(), ElasticMaterial{1e6, 0.5});
      },
      {"poissons_ratio"});
  LinearContactSolver solver(testing::unit_cube(), kMaterial);
  PlaneContactOptions options;
  options.normal_force = -1.0;
  RigidPlane top;
  top.point = Vec3(0, 0, 1.0);
  top.normal = -Vec3::UnitZ();
  expect_invalid([&] { solver.solve(top, options); }, {"normal_force", "> 0", "-1"});
  options.normal_force = 1.0;
  options.friction_coefficient = -0.1;
  expect_invalid([&] { solver.solve(top, options); }, {"friction_coefficient", "-0.1"});
  options.friction_coefficient = 0.5;
  top.normal = Vec3::Zero();
  expect_invalid([&] { solver.solve(top, options); }, {"RigidPlane", "non-zero"});
  // the cube pressed from above on its free top face converges
  top.normal = -Vec3::UnitZ();
  const PlaneContactResult r = solver.solve(top, options);
  EXPECT_EQ(r.status, SolveStatus::kConverged);
  EXPECT_NEAR(r.traction.sum(), 1.0, 1e-12);
}

}  // namespace
}  // namespace softgrasp::fem
