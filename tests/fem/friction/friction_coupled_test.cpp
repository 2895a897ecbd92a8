#include "softgrasp/fem/friction/friction_coupled.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/friction/friction.hpp"
#include "softgrasp/fem/friction/friction_coupled_internal.hpp"  // private (src/): pressure_mean
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

using ::testing::HasSubstr;

constexpr double kRadius = 0.01;
constexpr double kForce = 0.05;  // a/R ≈ 0.06: small strain, Hertz regime

struct Fixture {
  LinearContactSolver solver;
  RigidPlane plane;
  PlaneContactOptions options;
};

Fixture make_fixture(double nu, double mu) {
  SphereFingertipOptions so;
  so.radius = kRadius;
  so.contact_radius = hertz_sphere_on_plane(kRadius, 1e6, nu, kForce).contact_radius;
  so.elements_across_contact = 4.0;
  so.growth = 0.6;
  Fixture f{LinearContactSolver(make_sphere_fingertip(so), ElasticMaterial{1e6, nu}), {}, {}};
  f.plane.point = Vec3(0, 0, -kRadius);
  f.options.normal_force = kForce;
  f.options.friction_coefficient = mu;
  return f;
}

SlidingFriction translation_along_x() {
  SlidingFriction s;
  s.kind = SlidingFriction::Kind::kTranslation;
  s.direction = Vec3::UnitX();
  return s;
}

// With μ = 0 the loads are the frictionless ones: the same contact, to round-off.
TEST(FrictionCoupled, NoFrictionIsTheFrictionlessSolve) {
  Fixture f = make_fixture(0.3, 0.0);
  const PlaneContactResult plain = f.solver.solve(f.plane, f.options);
  const FrictionCoupledResult r = f.solver.solve(f.plane, f.options, translation_along_x());
  ASSERT_TRUE(r.converged());
  EXPECT_EQ(r.contact.patch.nodes, plain.patch.nodes);
  EXPECT_NEAR(r.contact.approach, plain.approach, 1e-9 * std::abs(plain.approach));
  EXPECT_LT((r.contact.traction - plain.traction).lpNorm<Eigen::Infinity>(), 1e-9 * kForce);
  EXPECT_LT(r.pressure_center_shift, 1e-9 * kRadius);
  EXPECT_EQ(r.force.norm(), 0.0);
}

// The solution satisfies what it claims: complementarity (exact active set), equilibrium, and —
// independently of the condensed system — the whole finger's force balance: the support
// reactions R = (K u) at the fixed nodes cancel the applied loads Σλ_i (m − μ v̂_i).
TEST(FrictionCoupled, TranslationSatisfiesContactAndForceBalance) {
  const double mu = 0.5;
  Fixture f = make_fixture(0.0, mu);
  const FrictionCoupledResult r = f.solver.solve(f.plane, f.options, translation_along_x());
  ASSERT_TRUE(r.converged()) << to_string(r.contact.status);
  EXPECT_LT(r.contact.residual, 1e-8);
  EXPECT_LT(r.contact.equilibrium_residual, 1e-8);
  EXPECT_NEAR(r.contact.traction.sum(), kForce, 1e-12 * kForce);
  EXPECT_GT(r.contact.gap.minCoeff(), -1e-9 * std::abs(r.contact.approach));
  EXPECT_LT(friction_coupled_force_balance(f.solver, r, f.plane.normal, mu), 1e-8);
  // full sliding along +x: the friction on the object is μF along +x
  EXPECT_NEAR(r.force.x(), mu * kForce, 1e-12 * kForce);
  EXPECT_NEAR(r.force.y(), 0.0, 1e-12 * kForce);
  EXPECT_EQ(r.updates, 1);  // a translation's slip directions never change
}

// Sliding shifts the pressure centre through the normal–tangential coupling (of relative size
// β = (1 − 2ν)/(2(1 − ν)) in a half-space, REFERENCES §4) and, on this finite hemisphere held at
// its base, through the tilt that the tangential load's moment causes: linear in μ for small μ.
// (The half-space ratio β(0.3)/β(0) = 4/7 is not a check here: the tilt term does not scale
// with β; measured 0.33.)
TEST(FrictionCoupled, PressureCentreShiftIsLinearInMu) {
  const auto shift_over_a = [](double nu, double mu) {
    Fixture f = make_fixture(nu, mu);
    const FrictionCoupledResult r = f.solver.solve(f.plane, f.options, translation_along_x());
    EXPECT_TRUE(r.converged());
    return r.pressure_center_shift / r.frictionless_contact_radius;
  };
  const double s_small = shift_over_a(0.0, 0.1);
  const double s = shift_over_a(0.0, 0.2);
  std::printf("COP shift / a at nu 0: mu 0.1 %.5f, mu 0.2 %.5f\n", s_small, s);
  EXPECT_GT(s, 1e-3);  // a real effect (3.5 % of a at μ = 0.2)
  // second-order terms are O(μ) relative: 10 % at μ = 0.2 is generous (measured 1.6 %)
  EXPECT_NEAR(s / s_small, 2.0, 0.2);
}

// Brute force on a coarse mesh: with the solver's active set A and slip directions, the
// uncondensed equations — K_ff u = Σ_a λ_a (m − μ v̂_a) e_a, m·(X_a + u_a − p) = δ on A,
// Σλ = F — solved as one dense system give the same λ, δ and u as the condensed unsymmetric
// active set (flexibility blocks); and the solver's state is complementary (checked above).
TEST(FrictionCoupled, CondensedSolveMatchesADenseSolveOfTheFullSystem) {
  const double mu = 0.6;
  SphereFingertipOptions so;
  so.radius = kRadius;
  so.contact_radius = 2.5e-3;  // coarse: a few hundred nodes
  so.elements_across_contact = 2.0;
  so.growth = 1.0;
  LinearContactSolver solver(make_sphere_fingertip(so), ElasticMaterial{1e6, 0.2});
  RigidPlane plane;
  plane.point = Vec3(0, 0, -kRadius);
  PlaneContactOptions options;
  options.normal_force = 2.0;
  options.friction_coefficient = mu;
  SlidingFriction torsion;
  const FrictionCoupledResult r = solver.solve(plane, options, torsion);
  ASSERT_TRUE(r.converged()) << to_string(r.contact.status) << " updates " << r.updates
                             << " slip change " << r.slip_change;
  const TetMesh& mesh = solver.mesh();
  const auto n = static_cast<int>(mesh.num_nodes());
  std::vector<int> free_index(static_cast<std::size_t>(3 * n), -1);
  int nf = 0;
  for (int i = 0; i < n; ++i) {
    if (mesh.is_fixed(i)) continue;
    for (int k = 0; k < 3; ++k) free_index[static_cast<std::size_t>(3 * i + k)] = nf++;
  }
  const std::vector<int>& active = r.contact.patch.nodes;
  const int na = static_cast<int>(active.size());
  ASSERT_LT(nf + na + 1, 4000) << "keep the dense system small";
  const Eigen::MatrixXd K = Eigen::MatrixXd(solver.stiffness());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nf + na + 1, nf + na + 1);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(nf + na + 1);
  for (int p = 0; p < 3 * n; ++p) {
    const int fp = free_index[static_cast<std::size_t>(p)];
    if (fp < 0) continue;
    for (int q = 0; q < 3 * n; ++q) {
      const int fq = free_index[static_cast<std::size_t>(q)];
      if (fq >= 0) A(fp, fq) = K(p, q);
    }
  }
  const Vec3 m(0, 0, 1);
  for (int a = 0; a < na; ++a) {
    const int node = active[static_cast<std::size_t>(a)];
    const Vec3 w = m - mu * r.slip_direction.row(node).transpose();
    for (int k = 0; k < 3; ++k) {
      const int fi = free_index[static_cast<std::size_t>(3 * node + k)];
      A(fi, nf + a) = -w(k);
      A(nf + a, fi) = m(k);
    }
    A(nf + a, nf + na) = -1.0;
    b(nf + a) = -m.dot(mesh.nodes().row(node).transpose() - plane.point);
    A(nf + na, nf + a) = 1.0;
  }
  b(nf + na) = options.normal_force;
  const Eigen::VectorXd x = A.partialPivLu().solve(b);
  double du = 0.0;
  double u_scale = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      const int fi = free_index[static_cast<std::size_t>(3 * i + k)];
      const double dense = fi >= 0 ? x(fi) : 0.0;
      du = std::max(du, std::abs(dense - r.contact.displacement(i, k)));
      u_scale = std::max(u_scale, std::abs(dense));
    }
  }
  double dl = 0.0;
  for (int a = 0; a < na; ++a) {
    dl = std::max(dl, std::abs(x(nf + a) - r.contact.traction(active[static_cast<std::size_t>(a)])));
  }
  // two direct solves of one well-conditioned system: agreement to round-off × condition
  EXPECT_LT(du, 1e-8 * u_scale);
  EXPECT_LT(dl, 1e-8 * options.normal_force);
  EXPECT_NEAR(x(nf + na), r.contact.approach, 1e-8 * std::abs(r.contact.approach));
}

// Torsion about the pressure centre of a symmetric body: by symmetry the COP stays put and the
// torsional friction stays Hertz's (3π/16)μFa to the mesh accuracy of the frictionless solve;
// the fixed point (COR = COP of the coupled tractions) converges in a few updates.
TEST(FrictionCoupled, TorsionAboutThePressureCentre) {
  const double mu = 0.5;
  Fixture f = make_fixture(0.0, mu);
  SlidingFriction torsion;  // rotation, COR at the COP
  const FrictionCoupledResult r = f.solver.solve(f.plane, f.options, torsion);
  ASSERT_TRUE(r.converged()) << to_string(r.contact.status) << " after " << r.updates;
  EXPECT_LE(r.updates, 25);  // measured 14: the COR ↔ COP map contracts slowly near the pole
  EXPECT_LT(r.slip_change, 1e-10);
  EXPECT_LT(friction_coupled_force_balance(f.solver, r, f.plane.normal, mu), 1e-8);
  // the mesh is not exactly axisymmetric: the shift is small against a, not zero
  EXPECT_LT(r.pressure_center_shift, 0.02 * r.frictionless_contact_radius);
  // torque about the COP with COR at the COP is τ_max of the coupled tractions, less the
  // regularisation's O(ε²/a²) near the COR (ε = 2 % of a; measured 7e-4)
  EXPECT_NEAR(r.torque, r.contact.patch.max_torque, 2e-3 * r.contact.patch.max_torque);
  const double hertz = 3.0 * 3.14159265358979323846 / 16.0 * mu * kForce *
                       hertz_sphere_on_plane(kRadius, 1e6, 0.0, kForce).contact_radius;
  std::printf("tau_max coupled %.6g, frictionless %.6g, Hertz %.6g\n", r.torque,
              r.frictionless_max_torque, hertz);
  // coupling changes τ_max only at second order for a symmetric patch (< 2 %); Hertz to 6 %
  // on this 4-elements-across mesh (the 3 % checks of the frictionless solver use 7)
  EXPECT_NEAR(r.torque, r.frictionless_max_torque, 0.02 * r.frictionless_max_torque);
  EXPECT_NEAR(r.torque, hertz, 0.06 * hertz);
  // the net friction force of pure torsion about the COP is small (mesh asymmetry only)
  EXPECT_LT(r.force.norm(), 0.05 * mu * kForce);
}

TEST(FrictionCoupled, RejectsBadSlidingOptions) {
  Fixture f = make_fixture(0.3, 0.5);
  SlidingFriction s;
  s.max_updates = 0;
  EXPECT_THAT([&] { f.solver.solve(f.plane, f.options, s); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("max_updates: must be >= 1, got 0")));
  s = SlidingFriction{};
  s.regularization = -0.1;
  EXPECT_THAT([&] { f.solver.solve(f.plane, f.options, s); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("regularization: must be in [0, 0.5]")));
  s = SlidingFriction{};
  s.tolerance = 0.1;
  EXPECT_THAT([&] { f.solver.solve(f.plane, f.options, s); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("tolerance: must be in (0, 1e-3]")));
  s = translation_along_x();
  s.direction = Vec3::Zero();
  EXPECT_THAT([&] { f.solver.solve(f.plane, f.options, s); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("direction: must be finite and non-zero")));
  s = SlidingFriction{};
  s.center_at_pressure_center = false;
  s.center_of_rotation = Vec3(std::nan(""), 0, 0);
  EXPECT_THAT([&] { f.solver.solve(f.plane, f.options, s); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("center_of_rotation: must be finite")));
  f.options.normal_force = -1.0;
  EXPECT_THAT([&] { f.solver.solve(f.plane, f.options, SlidingFriction{}); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("normal_force: must be > 0")));
}

// The COR ↔ COP map's weighted mean (friction_coupled_internal.hpp): exact on a small case, and
// no centre (no COR move, no settling) when Σλ ≤ 0. The solvers never reach that (they solve at
// F = Σλ > 0), so the guard is tested directly.
TEST(FrictionCoupled, PressureMeanWithoutPositivePressureHasNoCentre) {
  const std::vector<Vec3> x = {Vec3(0, 0, 0), Vec3(1e-3, 0, 0), Vec3(0, 2e-3, 0)};
  // (1 · x₀ + 3 · x₂) / 4 = (0, 1.5e-3, 0): exact in binary up to the rounding of 2e-3 (1 ulp)
  const std::optional<Vec3> c = internal::pressure_mean(x, {0, 2}, Eigen::Vector2d(1.0, 3.0));
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR((*c - Vec3(0, 1.5e-3, 0)).norm(), 0.0, 1e-18);
  EXPECT_FALSE(internal::pressure_mean(x, {}, Eigen::VectorXd()).has_value());
  EXPECT_FALSE(internal::pressure_mean(x, {0, 1}, Eigen::Vector2d(1.0, -1.0)).has_value());
  EXPECT_FALSE(internal::pressure_mean(x, {0, 1}, Eigen::Vector2d(-1.0, -2.0)).has_value());
  EXPECT_FALSE(internal::pressure_mean(x, {0}, Eigen::VectorXd::Constant(1, std::nan("")))
                   .has_value());

  // the plane z = 0, COR at the COP; patch size 1 mm, approach 0
  const SlidingFriction sliding;  // kRotation, center_at_pressure_center
  internal::SlipIteration it(sliding, Vec3::UnitZ(), Vec3::Zero(), 1e-3, Vec3::Zero(), 0.0);
  const double change = it.update_center(x, {0, 1}, Eigen::Vector2d(1.0, -1.0), 0.0);
  EXPECT_EQ(change, std::numeric_limits<double>::infinity());
  EXPECT_EQ(it.center_residual(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(it.center(), Vec3::Zero());  // kept
  EXPECT_FALSE(it.settled(0.0, change));
  // a positive pressure moves the COR to its centre again: (x₁ + x₂)/2, at distance √5/2 mm
  const double moved = it.update_center(x, {1, 2}, Eigen::Vector2d(2.0, 2.0), 0.0);
  EXPECT_NEAR((it.center() - Vec3(0.5e-3, 1e-3, 0)).norm(), 0.0, 1e-18);
  EXPECT_NEAR(moved, std::sqrt(5.0) * 0.5e-3, 1e-18);
  EXPECT_EQ(it.center_residual(), 0.0);
}

}  // namespace
}  // namespace softgrasp::fem
