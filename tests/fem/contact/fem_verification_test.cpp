// Verification of the linear contact solver beyond the Hertz spot checks: a frictionless flat-block
// patch test (uniform pressure) and the mesh convergence of the sphere Hertz case (docs/fem.md,
// "Verification").

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

// The block [0, L]×[0, W]×[0, H] as nx×ny×nz cubes of 6 Kuhn tets, the top face z = H fixed.
TetMesh block(double L, double W, double H, int nx, int ny, int nz) {
  return testing::kuhn_grid(testing::evenly_spaced(0.0, L, nx), testing::evenly_spaced(0.0, W, ny),
                            testing::evenly_spaced(0.0, H, nz),
                            [nz](int, int, int k) { return k == nz; });
}

// Frictionless patch test: a block held at its top, pushed up by a rigid plane on its bottom.
// With ν = 0 the exact solution is uniaxial strain, u = (0, 0, δ(1 − z/H)), ε_zz = −p/E, every
// lateral strain zero: the clamped top then exerts no lateral constraint (it is equivalent to a
// laterally free top) and the field is linear, so P1 tets reproduce it exactly. The contact
// tractions must be the consistent loads of the uniform pressure p = F/A, λ_i = p A_i with A_i
// a third of the bottom triangles around node i, to round-off: 1e-9 relative (condensed
// solve with one Cholesky factorization, residuals ~1e-13).
TEST(FemVerification, FlatBlockPatchTestGivesUniformPressure) {
  constexpr double L = 0.010, W = 0.008, H = 0.005;
  constexpr double E = 1e6, F = 1.0;
  LinearContactSolver solver(block(L, W, H, 6, 5, 3), ElasticMaterial{E, 0.0});
  RigidPlane plane;  // z = 0, outward normal +z: from the object (below) toward the block
  PlaneContactOptions o;
  o.normal_force = F;
  o.friction_coefficient = 1.0;
  const PlaneContactResult r = solver.solve(plane, o);
  ASSERT_EQ(r.status, SolveStatus::kConverged);
  const TetMesh& mesh = solver.mesh();
  const double p = F / (L * W);

  // tributary areas of the bottom nodes
  Eigen::VectorXd area = Eigen::VectorXd::Zero(mesh.num_nodes());
  for (Eigen::Index f = 0; f < mesh.boundary_faces().rows(); ++f) {
    const auto face = mesh.boundary_faces().row(f);
    const Vec3 a = mesh.nodes().row(face(0)).transpose();
    const Vec3 b = mesh.nodes().row(face(1)).transpose();
    const Vec3 c = mesh.nodes().row(face(2)).transpose();
    if (a.z() != 0.0 || b.z() != 0.0 || c.z() != 0.0) continue;
    for (int k = 0; k < 3; ++k) area(face(k)) += (b - a).cross(c - a).norm() / 6.0;
  }
  ASSERT_NEAR(area.sum(), L * W, 1e-15);
  int bottom = 0;
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    if (area(i) > 0.0) {
      ++bottom;
      EXPECT_TRUE(r.in_contact[static_cast<std::size_t>(i)]) << "bottom node " << i;
      EXPECT_NEAR(r.traction(i), p * area(i), 1e-9 * p * area(i)) << "node " << i;
    } else {
      EXPECT_EQ(r.traction(i), 0.0) << "node " << i;
    }
  }
  EXPECT_EQ(static_cast<int>(r.patch.nodes.size()), bottom);
  // the approach of uniaxial strain (E_oedometric = E at ν = 0) and the patch measures
  EXPECT_NEAR(r.approach, p * H / E, 1e-9 * p * H / E);
  EXPECT_NEAR(r.patch.normal_force, F, 1e-12 * F);
  EXPECT_NEAR(r.patch.area, L * W, 1e-9 * L * W);
  EXPECT_NEAR(r.patch.pressure_center.x(), L / 2, 1e-9 * L);
  EXPECT_NEAR(r.patch.pressure_center.y(), W / 2, 1e-9 * L);
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    EXPECT_NEAR(r.displacement(i, 0), 0.0, 1e-9 * r.approach);
    EXPECT_NEAR(r.displacement(i, 1), 0.0, 1e-9 * r.approach);
    EXPECT_NEAR(r.displacement(i, 2), r.approach * (1.0 - mesh.nodes()(i, 2) / H),
                1e-9 * r.approach);
  }
  // τ_max = μ Σλ_i |r_i − COP| is the nodal (trapezoidal-like) quadrature of μ p ∫|r| dA over
  // the rectangle [−a, a]×[−b, b] (half sides a, b; d = √(a² + b²)), whose exact value is
  // ∫|r| dA = (2/3)[2abd + a³ ln((b + d)/a) + b³ ln((a + d)/b)] (checked against a 4000² midpoint
  // sum to 1e-8). With λ_i = p A_i the torque is exactly the lumped rule μ p Σ A_i |r_i − c|
  // (to round-off), and that rule over-estimates the integral on 6×5 cells: the convex |r|
  // sampled at nodes, with its kink at the COP, measured +2.5 %; checked to 4 %.
  double lumped = 0.0;
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    lumped += p * area(i) * std::hypot(mesh.nodes()(i, 0) - L / 2, mesh.nodes()(i, 1) - W / 2);
  }
  EXPECT_NEAR(r.patch.max_torque, lumped, 1e-9 * lumped);
  const double a = L / 2, b = W / 2, d = std::hypot(a, b);
  const double integral =
      2.0 / 3.0 *
      (2.0 * a * b * d + a * a * a * std::log((b + d) / a) + b * b * b * std::log((a + d) / b));
  EXPECT_NEAR(r.patch.max_torque / (p * integral), 1.0, 0.04);
}

// Mesh convergence of the sphere Hertz case of docs/fem.md (R = 10 mm, E = 1 MPa, ν = 0.3,
// F = 0.05 N, a/R = 0.07) at 1.5, 2 and 4 elements across a (docs/fem.md has the table to 10).
// The torque error falls from −3.2 % to a plateau of −1.6 %; the plateau is not discretisation
// error but the patch being measured on the deformed surface: Hertz's surface points move inward
// by u_r(r) = −(1−2ν)(1+ν) p0 a²/(3E r) [1 − (1 − r²/a²)^{3/2}] (Johnson eq. 3.41a), which
// shrinks τ = μ∫p (r + u_r) dA by 16(π/4 − 8/15)/π · 2(1−2ν)/(3π(1−ν)) · a/R = 0.156 a/R
// (−1.09 % here) and a by u_r(a)/a = −2(1−2ν)/(3π(1−ν)) a/R (−0.85 %). Against that corrected
// reference the torque is within 0.6 % from n = 2 on; checked to 1 %. The contact radius
// oscillates with the mesh (its edge is located to a fraction of h: +0.04 %, −2.1 %, −1.1 % at
// n = 2, 3, 4), so only the 3 % is checked.
TEST(FemVerification, SphereHertzMeshConvergence) {
  constexpr double R = 0.01, E = 1e6, nu = 0.3, F = 0.05, mu = 0.5;
  const HertzContact h = hertz_sphere_on_plane(R, E, nu, F);
  const double a_over_r = h.contact_radius / R;
  const double shift = 2.0 * (1.0 - 2.0 * nu) / (3.0 * std::numbers::pi * (1.0 - nu)) * a_over_r;
  const double tau_corrected =
      mu * h.max_torque_per_mu *
      (1.0 - 16.0 * (std::numbers::pi / 4.0 - 8.0 / 15.0) / std::numbers::pi * shift);
  std::vector<double> tau_error, a_error;
  for (double n : {1.5, 2.0, 4.0}) {
    SphereFingertipOptions so;
    so.radius = R;
    so.contact_radius = h.contact_radius;
    so.elements_across_contact = n;
    LinearContactSolver solver(make_sphere_fingertip(so), ElasticMaterial{E, nu});
    RigidPlane plane;
    plane.point = Vec3(0, 0, -R);
    PlaneContactOptions o;
    o.normal_force = F;
    o.friction_coefficient = mu;
    const PlaneContactResult r = solver.solve(plane, o);
    ASSERT_EQ(r.status, SolveStatus::kConverged) << n;
    tau_error.push_back(r.patch.max_torque / (mu * h.max_torque_per_mu) - 1.0);
    a_error.push_back(r.patch.contact_radius / h.contact_radius - 1.0);
    std::printf(
        "n = %.1f: %ld nodes, a error %+.2f %% (corrected %+.2f %%), tau error %+.2f %% "
        "(corrected %+.2f %%)\n",
        n, static_cast<long>(solver.mesh().num_nodes()), 100 * a_error.back(),
        100 * (r.patch.contact_radius / (h.contact_radius * (1.0 - shift)) - 1.0),
        100 * tau_error.back(), 100 * (r.patch.max_torque / tau_corrected - 1.0));
    if (n >= 2.0) {
      EXPECT_LT(std::abs(r.patch.max_torque / tau_corrected - 1.0), 0.01) << n;
      EXPECT_LT(std::abs(a_error.back()), 0.03) << n;
      EXPECT_LT(std::abs(tau_error.back()), 0.03) << n;
    }
  }
  // the torque error shrinks onto its plateau
  EXPECT_LT(std::abs(tau_error[1]), std::abs(tau_error[0]));
  EXPECT_LT(std::abs(tau_error[2]), std::abs(tau_error[1]) + 0.001);
}

}  // namespace
}  // namespace softgrasp::fem
