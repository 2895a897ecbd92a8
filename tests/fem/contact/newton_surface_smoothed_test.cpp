// NewtonContactSolver::solve(RigidSurface, d, options) with ContactMethod::kSmoothed: the paper's
// eq. (7) on the true gaps φ(X_i + u_i − δ d) of curved rigid bodies, checked against the exact
// active set (the same equations at ε → 0), the plane smoothed solve (a ball of huge radius) and
// two-body Hertz.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

using testing::expect_invalid;

constexpr double kR1 = 0.01;  // fingertip radius R1 = 10 mm, pole at (0, 0, −R1)
const ElasticMaterial kMaterial{1.0e6, 0.3};
const Vec3 kUp = Vec3::UnitZ();  // the rigid bodies move up toward the pole

// hemisphere graded for a contact radius a
TetMesh fingertip(double a, double across, double growth = 0.6) {
  SphereFingertipOptions o;
  o.radius = kR1;
  o.contact_radius = a;
  o.elements_across_contact = across;
  o.growth = growth;
  return make_sphere_fingertip(o);
}

// bodies of radius R2 touching the pole from below at zero approach
RigidSurface ball_below(double R2) { return RigidSurface::sphere(Vec3(0, 0, -kR1 - R2), R2); }
RigidSurface cylinder_below(double R2) {
  return RigidSurface::cylinder(Vec3(0, 0, -kR1 - R2), Vec3::UnitX(), R2);
}

double hertz_radius(double R2, const ElasticMaterial& m, double force) {
  return hertz_sphere_on_plane(1.0 / (1.0 / kR1 + 1.0 / R2), m.youngs_modulus, m.poissons_ratio,
                               force)
      .contact_radius;
}

NewtonContactOptions options(double force, MaterialModel model, double smoothing) {
  NewtonContactOptions o;
  o.normal_force = force;
  o.friction_coefficient = 0.5;
  o.material_model = model;
  o.method = smoothing > 0.0 ? ContactMethod::kSmoothed : ContactMethod::kActiveSet;
  if (smoothing > 0.0) o.smoothing = smoothing;
  o.tolerance = 1e-10;
  return o;
}

void print(const char* what, const PlaneContactResult& r) {
  std::printf(
      "%s: %s, %d iterations, %d factorizations, residual %.1e, delta %.6f mm, a %.5f mm, %zu "
      "contact nodes, tau_max %.5e N m\n",
      what, to_string(r.status), r.iterations, r.linear_solves, r.residual, 1e3 * r.approach,
      1e3 * r.patch.contact_radius, r.patch.nodes.size(), r.patch.max_torque);
}

// Relative deviations of a smoothed solution s from the exact one x: approach, contact area,
// τ_max and the largest nodal force difference over the largest exact nodal force.
struct Deviation {
  double delta, area, tau, lambda;
  double max() const { return std::max({delta, area, tau, lambda}); }
};
Deviation deviation(const PlaneContactResult& s, const PlaneContactResult& x) {
  double dl = 0.0;
  for (Eigen::Index i = 0; i < x.traction.size(); ++i)
    dl = std::max(dl, std::abs(s.traction(i) - x.traction(i)));
  return {std::abs(s.approach / x.approach - 1), std::abs(s.patch.area / x.patch.area - 1),
          std::abs(s.patch.max_torque / x.patch.max_torque - 1), dl / x.traction.maxCoeff()};
}
void print(const char* what, const Deviation& d) {
  std::printf("%s: delta %.2e, area %.2e, tau_max %.2e, lambda %.2e\n", what, d.delta, d.area,
              d.tau, d.lambda);
}

// What every converged smoothed solution satisfies, recomputed here from the result alone with
// the linear stiffness K (the solver's k_i = m⁰ᵀK_ii m⁰ at the rest closest point's normal m⁰,
// λ̃_i = λ_i/k_i): the force along d, the true gap and normal, g_i λ̃_i = ε at every candidate,
// no penetration beyond the w tolerance, contact nodes within √ε of the surface and the force
// the smoothing leaks off the patch. ε = (smoothing·ℓ)² with ℓ the approach of the iterate where
// the solver froze it; it is read back from the result (the node nearest the kink g = λ̃) and
// ℓ/δ is returned.
double expect_smoothed_contact(const PlaneContactResult& r, const TetMesh& mesh,
                               const Eigen::SparseMatrix<double>& K, const RigidSurface& surface,
                               const NewtonContactOptions& o) {
  EXPECT_EQ(r.status, SolveStatus::kConverged) << to_string(r.status);
  if (r.status != SolveStatus::kConverged) return 0.0;
  const double delta = std::abs(r.approach);
  // Σλ_i (m_i·d) − F is the δ residual of the returned iterate, < tolerance·F = 1e-10 F
  Vec3 resultant = Vec3::Zero();
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i)
    resultant += r.traction(i) * r.contact_normal.row(i).transpose();
  EXPECT_NEAR(resultant.dot(kUp), o.normal_force, 1e-10 * o.normal_force);
  EXPECT_LT(r.residual, o.tolerance);
  std::vector<int> nodes;
  std::vector<double> lt(static_cast<std::size_t>(mesh.num_nodes()), 0.0);
  double eps = 0.0, kink = -1.0;
  for (int i : mesh.boundary_nodes()) {
    if (mesh.is_fixed(i)) continue;
    nodes.push_back(i);
    const Vec3 x = mesh.nodes().row(i).transpose() + r.displacement.row(i).transpose();
    const SurfacePoint sp = closest_surface_point(surface, x - r.approach * kUp);
    // the reported gap is the true φ and the force direction its gradient (same doubles)
    EXPECT_EQ(sp.signed_distance, r.gap(i));
    EXPECT_LT((r.contact_normal.row(i).transpose() - sp.normal).norm(), 1e-15) << i;
    const Vec3 m0 = closest_surface_point(surface, mesh.nodes().row(i).transpose()).normal;
    const double k = m0.dot(Eigen::Matrix3d(K.block(3 * i, 3 * i, 3, 3)) * m0);
    const double l = r.traction(i) / k;
    lt[static_cast<std::size_t>(i)] = l;
    if (std::min(r.gap(i), l) > kink) kink = std::min(r.gap(i), l), eps = r.gap(i) * l;
  }
  const double sqrt_eps = std::sqrt(eps);
  const double ell = sqrt_eps / o.smoothing;
  double off_patch = 0.0;
  for (int i : nodes) {
    const double g = r.gap(i), l = lt[static_cast<std::size_t>(i)];
    // w ≤ min(g, λ̃) and |w| < tolerance·ℓ: g, λ̃ ≥ −tolerance·ℓ (no penetration beyond it)
    EXPECT_GE(g, -o.tolerance * ell) << "node " << i;
    EXPECT_GE(l, -o.tolerance * ell) << "node " << i;
    // w = 0 ⇔ g λ̃ = ε; a residual w moves the product by ≈ |w|(g + λ̃) ≤ tolerance·ℓ(g + λ̃)
    EXPECT_NEAR(g * l / eps, 1.0, 2.0 * o.tolerance * ell * (g + l) / eps + 1e-12) << i;
    // on the patch λ̃ > g, so 0 < g < √ε = smoothing·ℓ; off it λ̃ ≤ √ε
    // (ε itself is known to 2·tolerance/smoothing, read at the kink where g ≈ λ̃ ≈ √ε)
    const double slack = 1.0 + 4.0 * o.tolerance / o.smoothing;
    if (r.in_contact[static_cast<std::size_t>(i)]) {
      EXPECT_LE(g, sqrt_eps * slack) << "node " << i;
    } else {
      EXPECT_LE(l, sqrt_eps * slack) << "node " << i;
      off_patch += r.traction(i);
    }
  }
  std::printf("  sqrt(eps) = smoothing x %.3f delta, force off the patch %.2e F\n", ell / delta,
              off_patch / o.normal_force);
  return ell / delta;
}

// The active-set and smoothed (options o) solves of one problem: the smoothed solution's checks
// and its largest deviation from the active set, below `tol`. Returns the smoothed solution.
PlaneContactResult expect_near_active_set(NewtonContactSolver& newton, const RigidSurface& body,
                                          const NewtonContactOptions& o,
                                          const Eigen::SparseMatrix<double>& K, double tol,
                                          const char* what) {
  NewtonContactOptions xo = o;
  xo.method = ContactMethod::kActiveSet;
  const PlaneContactResult exact = newton.solve(body, kUp, xo);
  const PlaneContactResult r = newton.solve(body, kUp, o);
  std::printf("%s\n", what);
  print("  active set", exact);
  print("  smoothed", r);
  EXPECT_EQ(exact.status, SolveStatus::kConverged);
  expect_smoothed_contact(r, newton.mesh(), K, body, o);
  const Deviation dev = deviation(r, exact);
  print("  deviation from the active set", dev);
  EXPECT_LT(dev.max(), tol);
  return r;
}

// Linear material, linear tets, 10 mm ball and cylinder at 30 mN (a/R ≈ 0.05): the smoothed
// solve approaches the active set as ε shrinks. Contact nodes float at g = ε/λ̃ < √ε and nodes
// off the patch carry λ̃ = ε/g; both shift δ, the patch edge and τ_max. From rest ℓ freezes at
// the second iterate's approach, 5.3 δ here (√ε = 5.3e-3 δ at smoothing 1e-3). Measured (ball,
// cylinder), the largest of the deviations in δ, area, τ_max and max |Δλ|/λ_max: smoothing 1e-3
// 1.5e-2, 1.5e-2 (area and λ); 1e-5 2.7e-6, 2.5e-6. Tolerances 3e-2 and 1e-5, and the 1e-5
// deviation at least 100× smaller (ε 1e4× smaller; the leak scales between √ε and ε).
TEST(FemNewtonSurfaceSmoothed, MatchesTheActiveSetOnBallAndCylinder) {
  const double force = 0.03, R2 = 0.01;
  const TetMesh mesh = fingertip(hertz_radius(R2, kMaterial, force), 2.0);
  NewtonContactSolver newton(mesh, kMaterial);
  const Eigen::SparseMatrix<double> K = assemble_stiffness(mesh, kMaterial);
  for (const RigidSurface& body : {ball_below(R2), cylinder_below(R2)}) {
    std::printf("%s\n", to_string(body.shape));
    const PlaneContactResult exact =
        newton.solve(body, kUp, options(force, MaterialModel::kLinear, 0.0));
    ASSERT_EQ(exact.status, SolveStatus::kConverged);
    print("  active set", exact);
    Deviation dev[2];
    const double smoothing[2] = {1e-3, 1e-5};
    const double tol[2] = {3e-2, 1e-5};
    for (int k = 0; k < 2; ++k) {
      const NewtonContactOptions o = options(force, MaterialModel::kLinear, smoothing[k]);
      const PlaneContactResult r = newton.solve(body, kUp, o);
      print(k == 0 ? "  smoothed 1e-3" : "  smoothed 1e-5", r);
      expect_smoothed_contact(r, mesh, K, body, o);
      EXPECT_EQ(r.element, ElementKind::kLinearTet);
      EXPECT_GE(r.linearizations, 1);
      dev[k] = deviation(r, exact);
      print("  deviation from the active set", dev[k]);
      EXPECT_LT(dev[k].max(), tol[k]);
    }
    EXPECT_LT(dev[1].max(), dev[0].max() / 100.0);
  }
}

// A ball of radius R2 ≫ R1 is nearly the plane: Hertz's R = R1 R2/(R1 + R2) differs from R1 by
// R1/R2, so δ, a and τ_max move by O(R1/R2) (a ∝ R^{1/3}: −R1/(3R2)). Measured against the plane
// smoothed solve (largest deviation, the area): R2 = 1 m 7.9e-3, 10 m 8.0e-4 = 0.8 R1/R2:
// tolerance 1.5 R1/R2 and the deviation shrinking with R2 (≥ 5× for 10× R2; measured 9.8×). At
// 10 m the round-off of φ (|x − c| − R2, 2e-15 m) stays below w's tolerance 1e-9 ℓ ≈ 1e-13 m.
TEST(FemNewtonSurfaceSmoothed, HugeBallIsThePlaneSmoothedSolve) {
  const double force = 0.03;
  const TetMesh mesh = fingertip(hertz_radius(1e9, kMaterial, force), 2.0);
  NewtonContactSolver newton(mesh, kMaterial);
  NewtonContactOptions o = options(force, MaterialModel::kLinear, 1e-4);
  o.tolerance = 1e-9;
  RigidPlane plane;
  plane.point = Vec3(0, 0, -kR1);
  const PlaneContactResult flat = newton.solve(plane, o);
  ASSERT_EQ(flat.status, SolveStatus::kConverged);
  print("plane", flat);
  double previous = 1.0;
  for (const double R2 : {1.0, 10.0}) {
    const PlaneContactResult r = newton.solve(ball_below(R2), kUp, o);
    ASSERT_EQ(r.status, SolveStatus::kConverged) << R2;
    print(R2 == 1.0 ? "ball 1 m" : "ball 10 m", r);
    const Deviation dev = deviation(r, flat);
    print("  deviation from the plane", dev);
    EXPECT_LT(dev.max(), 1.5 * kR1 / R2);
    EXPECT_LT(dev.max(), previous / 5.0);
    previous = dev.max();
  }
}

// Neo-Hookean against a 10 mm ball (the mesh and load of newton_surface_test's two-body Hertz
// test): smoothing 1e-5 agrees with the active set to the linear test's 1e-5 (measured 1.3e-7:
// started from the linear solve, ℓ freezes near the final δ), and with Hertz (1/R = 1/R1 +
// 1/R2) as there: a within 3 % (measured −1.8 %), τ_max 4 % (−3.0 %). A warm start from the
// 0.6 F smoothed solution and two load steps give the solve from rest to 1e-5 (ε differs
// with the ℓ each run freezes; the 1e-5 bound of the active set comparison covers it).
TEST(FemNewtonSurfaceSmoothed, NeoHookeanBallMatchesActiveSetAndTwoBodyHertz) {
  const double force = 0.03, R2 = 0.01, mu = 0.5;
  const double R = 1.0 / (1.0 / kR1 + 1.0 / R2);
  const HertzContact hertz =
      hertz_sphere_on_plane(R, kMaterial.youngs_modulus, kMaterial.poissons_ratio, force);
  const TetMesh mesh = fingertip(hertz.contact_radius, 4.0, 1.0);
  NewtonContactSolver newton(mesh, kMaterial);
  const Eigen::SparseMatrix<double> K = assemble_stiffness(mesh, kMaterial);
  const RigidSurface ball = ball_below(R2);
  const NewtonContactOptions o = options(force, MaterialModel::kNeoHookean, 1e-5);
  const PlaneContactResult r =
      expect_near_active_set(newton, ball, o, K, 1e-5, "neo-Hookean ball, smoothing 1e-5");
  ASSERT_EQ(r.status, SolveStatus::kConverged);
  std::printf("smoothed vs two-body Hertz: a %+.2f %%, tau_max %+.2f %%\n",
              100 * (r.patch.contact_radius / hertz.contact_radius - 1),
              100 * (r.patch.max_torque / (mu * hertz.max_torque_per_mu) - 1));
  EXPECT_NEAR(r.patch.contact_radius / hertz.contact_radius, 1.0, 0.03);
  EXPECT_NEAR(r.patch.max_torque / (mu * hertz.max_torque_per_mu), 1.0, 0.04);
  // warm start and load steps
  NewtonContactOptions wo = options(0.6 * force, MaterialModel::kNeoHookean, 1e-5);
  const PlaneContactResult part = newton.solve(ball, kUp, wo);
  ASSERT_EQ(part.status, SolveStatus::kConverged);
  wo.normal_force = force;
  wo.warm_start = &part;
  const PlaneContactResult warm = newton.solve(ball, kUp, wo);
  NewtonContactOptions so = o;
  so.load_steps = 2;
  const PlaneContactResult stepped = newton.solve(ball, kUp, so);
  print("warm from 0.6 F", warm);
  print("two load steps", stepped);
  for (const PlaneContactResult* other : {&warm, &stepped}) {
    expect_smoothed_contact(*other, mesh, K, ball, o);
    print("  deviation from the solve from rest", deviation(*other, r));
    EXPECT_LT(deviation(*other, r).max(), 1e-5);
  }
}

// ν = 0.49 on the cylinder: the ANP element (kAuto), linear material, smoothed against the
// active set on the same element (measured 7.5e-8 at 1e-5; tolerance 1e-5 as above).
TEST(FemNewtonSurfaceSmoothed, AnpOnACylinderMatchesTheActiveSet) {
  const ElasticMaterial rubber{1.0e6, 0.49};
  const double force = 0.03, R2 = 0.01;
  const TetMesh mesh = fingertip(hertz_radius(R2, rubber, force), 2.0);
  NewtonContactSolver newton(mesh, rubber);
  const PlaneContactResult r = expect_near_active_set(
      newton, cylinder_below(R2), options(force, MaterialModel::kLinear, 1e-5),
      assemble_stiffness(mesh, rubber, ElementKind::kAveragedNodalPressure), 1e-5,
      "ANP cylinder, nu 0.49, smoothing 1e-5");
  EXPECT_EQ(r.element, ElementKind::kAveragedNodalPressure);
  EXPECT_TRUE(r.warning.empty());
}

TEST(FemNewtonSurfaceSmoothed, RejectionsAndNonConvergence) {
  NewtonContactSolver newton(fingertip(hertz_radius(0.01, kMaterial, 0.02), 2.0), kMaterial);
  const RigidSurface ball = ball_below(0.01);
  const NewtonContactOptions no = options(0.02, MaterialModel::kLinear, 1e-5);
  for (const double bad : {0.0, -1e-5, 0.5, std::numeric_limits<double>::quiet_NaN()}) {
    NewtonContactOptions o = no;
    o.smoothing = bad;
    expect_invalid([&] { newton.solve(ball, kUp, o); },
                   {"NewtonContactOptions.smoothing", "(0, 0.1]"});
  }
  {
    NewtonContactOptions o = no;
    o.smoothing = 0.5;
    expect_invalid([&] { newton.solve(cylinder_below(0.01), kUp, o); }, {"smoothing", "0.5"});
  }
  expect_invalid(
      [&] { newton.solve(RigidSurface::cylinder(Vec3::Zero(), Vec3::Zero(), 0.01), kUp, no); },
      {"RigidSurface"});
  expect_invalid([&] { newton.solve(ball, Vec3::Zero(), no); }, {"approach_direction"});
  // two iterations cannot converge from rest: a status and the residual, no patch numbers
  NewtonContactOptions few = no;
  few.max_iterations = 2;
  const PlaneContactResult r = newton.solve(ball, kUp, few);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations);
  EXPECT_TRUE(std::isfinite(r.residual));
  EXPECT_GT(r.residual, few.tolerance);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_TRUE(r.patch.nodes.empty());
  EXPECT_EQ(r.patch.area, 0.0);
}

}  // namespace
}  // namespace softgrasp::fem
