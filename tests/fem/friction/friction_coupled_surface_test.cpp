// Sliding friction that deforms the finger against curved rigid bodies (issue 3 item 4):
// solve_friction_coupled(NewtonContactSolver&, const RigidSurface&, d, ...) against the plane
// coupled solve (a ball of radius 1e3 R1), the frictionless curved solve (μ = 0), the whole
// finger's force and moment balance, two-body Hertz torsion, the COP shift of translation and
// every rejection.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/friction/friction_coupled_newton.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

using testing::expect_invalid;

constexpr double kR1 = 0.01;     // fingertip radius (m), pole at (0, 0, −R1)
constexpr double kForce = 0.05;  // N: a/R1 ≈ 0.07 on the plane at E = 1 MPa (Hertz regime)
constexpr double kMu = 0.5;
const ElasticMaterial kMaterial{1.0e6, 0.3};
const Vec3 kUp = Vec3::UnitZ();  // the rigid bodies move up toward the pole

// A hemisphere graded for the Hertz patch of effective radius R at kForce.
TetMesh fingertip(double R, double across) {
  SphereFingertipOptions o;
  o.radius = kR1;
  o.contact_radius =
      hertz_sphere_on_plane(R, kMaterial.youngs_modulus, kMaterial.poissons_ratio, kForce)
          .contact_radius;
  o.elements_across_contact = across;
  o.growth = 0.6;
  return make_sphere_fingertip(o);
}

RigidSurface ball_below(double R2) { return RigidSurface::sphere(Vec3(0, 0, -kR1 - R2), R2); }

RigidPlane plane_below_pole() {
  RigidPlane p;
  p.point = Vec3(0, 0, -kR1);
  p.normal = kUp;
  return p;
}

SlidingFriction translation_along_x() {
  SlidingFriction s;
  s.kind = SlidingFriction::Kind::kTranslation;
  s.direction = Vec3::UnitX();
  return s;
}

NewtonContactOptions options(MaterialModel model, double mu = kMu) {
  NewtonContactOptions o;
  o.normal_force = kForce;
  o.friction_coefficient = mu;
  o.material_model = model;
  o.element = ElementKind::kLinearTet;
  return o;
}

double max_abs(const Eigen::VectorXd& v) { return v.lpNorm<Eigen::Infinity>(); }

void print(const char* what, const FrictionCoupledResult& r) {
  const Vec3& c = r.contact.patch.pressure_center;
  std::printf(
      "%s: %s, %d updates, %d factorizations, residual %.2e, load change %.2e; COP (%.4g, %.4g) "
      "mm, shift %.4g a, a %.5g mm, torque %.8g N m (frictionless tau_max %.8g)\n",
      what, to_string(r.contact.status), r.updates, r.contact.linear_solves, r.contact.residual,
      r.load_change, 1e3 * c.x(), 1e3 * c.y(),
      r.pressure_center_shift / r.frictionless_contact_radius, 1e3 * r.contact.patch.contact_radius,
      r.torque, r.frictionless_max_torque);
}

// A ball of radius R_b = 1e3 R1 is a plane to first order in R1/R_b: the extra gap s²/(2R_b)
// over the patch against the indentation scale a²/(2R1) is R1/R_b = 1e-3. In two-body Hertz
// (1/R = 1/R1 + 1/R_b) a ∝ R^(1/3), p0 ∝ R^(−2/3), δ ∝ R^(−1/3), τ ∝ Fa: relative changes
// (1/3, 2/3, 1/3, 1/3)·R1/R_b. Checked with the margin 2 R1/R_b: each λ_i to 2e-3 of the largest,
// τ and a to 2e-3 relative, COP to 2e-3 a (both meshes and solvers identical, so the discretisation
// cancels). The linear material on linear tets keeps it cheap (the same equations as neo-Hookean);
// rotation about a prescribed COR off the pole (torsion about the COP: the Hertz test below).
TEST(FrictionCoupledSurface, LargeBallIsThePlane) {
  const double Rb = 1e3 * kR1, tol = 2.0 * kR1 / Rb;
  const TetMesh mesh = fingertip(kR1, 2.0);
  NewtonContactSolver solver(mesh, kMaterial);
  const NewtonContactOptions o = options(MaterialModel::kLinear);
  const RigidSurface ball = ball_below(Rb);
  SlidingFriction turn;
  turn.center_at_pressure_center = false;
  turn.center_of_rotation = Vec3(2e-4, 1e-4, -kR1);  // ≈ (0.29, 0.14) a off the pole
  for (const SlidingFriction& sliding : {translation_along_x(), turn}) {
    const char* what =
        sliding.kind == SlidingFriction::Kind::kTranslation ? "translation" : "rotation";
    const FrictionCoupledResult p = solve_friction_coupled(solver, plane_below_pole(), o, sliding);
    const FrictionCoupledResult b = solve_friction_coupled(solver, ball, kUp, o, sliding);
    print(what, p);
    print(what, b);
    ASSERT_TRUE(p.converged()) << what;
    ASSERT_TRUE(b.converged()) << what << ": " << to_string(b.contact.status);
    const double a = p.contact.patch.contact_radius;
    EXPECT_LT(max_abs(b.contact.traction - p.contact.traction), tol * max_abs(p.contact.traction))
        << what;
    EXPECT_NEAR(b.contact.patch.contact_radius, a, tol * a) << what;
    EXPECT_LT((b.contact.patch.pressure_center - p.contact.patch.pressure_center).norm(), tol * a)
        << what;
    EXPECT_NEAR(b.torque, p.torque, tol * std::abs(p.torque) + 1e-12 * kMu * kForce * a) << what;
    EXPECT_LT((b.center_of_rotation - p.center_of_rotation).norm(), tol * a) << what;
    EXPECT_LT((b.force - p.force).norm(), tol * kMu * kForce) << what;
    // the coupling's own COP shift (2.5 % of a in translation) is matched to the same 2e-3 a
    EXPECT_NEAR(b.pressure_center_shift, p.pressure_center_shift, tol * a) << what;
    if (sliding.kind == SlidingFriction::Kind::kTranslation) {
      // RigidSurface::plane with d along its normal is handed to the plane overload: bit for bit
      const FrictionCoupledResult q =
          solve_friction_coupled(solver, RigidSurface::plane(plane_below_pole()), kUp, o, sliding);
      EXPECT_TRUE(q.contact.traction == p.contact.traction);
      EXPECT_TRUE(q.contact.displacement == p.contact.displacement);
      EXPECT_EQ(q.torque, p.torque);
      ASSERT_EQ(q.contact.contact_normal.rows(), mesh.num_nodes());
      EXPECT_TRUE(Vec3(q.contact.contact_normal.row(0).transpose()) == kUp);
    }
  }
}

// μ = 0: no friction load, so the first update's warm-started solve is already converged and the
// result is the frictionless curved Newton solve, to its round-off (1e-12).
TEST(FrictionCoupledSurface, NoFrictionIsTheFrictionlessCurvedSolve) {
  const double R2 = 0.01;
  const TetMesh mesh = fingertip(1.0 / (1.0 / kR1 + 1.0 / R2), 2.0);
  NewtonContactSolver solver(mesh, kMaterial);
  const NewtonContactOptions o = options(MaterialModel::kLinear, 0.0);
  const RigidSurface ball = ball_below(R2);
  const PlaneContactResult plain = solver.solve(ball, kUp, o);
  ASSERT_EQ(plain.status, SolveStatus::kConverged);
  {
    const FrictionCoupledResult r =
        solve_friction_coupled(solver, ball, kUp, o, translation_along_x());
    ASSERT_TRUE(r.converged()) << to_string(r.contact.status);
    EXPECT_EQ(r.updates, 1);
    EXPECT_EQ(r.contact.patch.nodes, plain.patch.nodes);
    EXPECT_LT(max_abs(r.contact.traction - plain.traction), 1e-12 * kForce);
    EXPECT_NEAR(r.contact.approach, plain.approach, 1e-12 * std::abs(plain.approach));
    EXPECT_LT(r.pressure_center_shift, 1e-12 * kR1);
    EXPECT_EQ(r.force.norm(), 0.0);
    EXPECT_EQ(r.torque, 0.0);
    EXPECT_EQ(r.load_change, 0.0);
  }
}

// Neo-Hookean against a ball R2 = 10 mm, sliding along x and turning about a prescribed COR off
// the patch centre (net force and torque both non-zero; projected on the ball): the whole
// finger's force balance (reactions = re-evaluated internal forces at the fixed nodes, against
// Σλ_i(m_i − μv̂_i), m_i recomputed from the geometry) and moment balance (Σ x × f over the
// deformed body: the internal forces carry no net moment), complementarity, Σλ_i(m_i·d) = F and
// each v̂_i in its node's tangent plane. Tolerances: the imbalance is bounded by Newton's force
// residual (per DoF, relative to F) plus the loads' lag (load_change); at the default 1e-9 an
// update can stop at 8e-10 F (measured: 9.6e-10 imbalance for torsion about the COP), so the
// solves here run at tolerance 1e-11 and the balance is checked to 1e-10 (F and F·R1), far below
// a missing friction term (μF = 0.5 F). (Torsion about the COP at 1e-11 does not settle within
// 40 updates: the COR ↔ COP iteration converges linearly.)
TEST(FrictionCoupledSurface, NeoHookeanBallBalancesForcesAndMoments) {
  const double R2 = 0.01;
  const TetMesh mesh = fingertip(1.0 / (1.0 / kR1 + 1.0 / R2), 2.0);
  NewtonContactSolver solver(mesh, kMaterial);
  NewtonContactOptions o = options(MaterialModel::kNeoHookean);
  o.tolerance = 1e-11;
  const RigidSurface ball = ball_below(R2);
  SlidingFriction turn;
  turn.center_at_pressure_center = false;
  turn.center_of_rotation = Vec3(2e-4, 1e-4, -kR1);  // ≈ (0.37, 0.19) a off the pole
  for (const SlidingFriction& sliding : {translation_along_x(), turn}) {
    const bool translation = sliding.kind == SlidingFriction::Kind::kTranslation;
    const FrictionCoupledResult r = solve_friction_coupled(solver, ball, kUp, o, sliding);
    print(translation ? "neo-Hookean ball, translation" : "neo-Hookean ball, rotation", r);
    ASSERT_TRUE(r.converged()) << to_string(r.contact.status) << " after " << r.updates;
    const double balance =
        friction_coupled_force_balance(solver, r, ball, kUp, kMu, MaterialModel::kNeoHookean);
    const Eigen::Index n = mesh.num_nodes();
    Eigen::VectorXd u(3 * n);
    for (Eigen::Index i = 0; i < n; ++i) u.segment<3>(3 * i) = r.contact.displacement.row(i);
    const BodyResponse body =
        compute_body_response(mesh, solver.material_field(), MaterialModel::kNeoHookean,
                              ElementKind::kLinearTet, u, false);
    ASSERT_TRUE(body.valid);
    Vec3 moment = Vec3::Zero();
    Vec3 resultant = Vec3::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Vec3 x = mesh.nodes().row(i).transpose() + u.segment<3>(3 * i);
      const Vec3 m = closest_surface_point(ball, x - r.contact.approach * kUp, kUp).normal;
      const Vec3 v = r.slip_direction.row(i).transpose();
      const double lam = r.contact.traction(i);
      const Vec3 f = mesh.is_fixed(static_cast<int>(i)) ? Vec3(body.force.segment<3>(3 * i))
                                                        : Vec3(lam * (m - kMu * v));
      moment += x.cross(f);
      if (lam > 0.0) {
        resultant += lam * m;
        EXPECT_LT(std::abs(m.dot(v)), 1e-9) << i;  // in the node's tangent plane
        EXPECT_LE(v.norm(), 1.0 + 1e-12) << i;
        EXPECT_LE(std::abs(r.contact.gap(i)), 1e-9 * r.contact.approach) << i;
      } else {
        EXPECT_EQ(lam, 0.0) << i;
        if (!mesh.is_fixed(static_cast<int>(i))) {
          EXPECT_GE(r.contact.gap(i), -1e-9 * r.contact.approach) << i;
        }
      }
    }
    std::printf("  force balance %.3g, moment balance %.3g F R1\n", balance,
                moment.norm() / (kForce * kR1));
    EXPECT_LT(balance, 1e-10);
    EXPECT_LT(moment.norm(), 1e-10 * kForce * kR1);
    EXPECT_NEAR(resultant.dot(kUp), kForce, 1e-9 * kForce);
    if (translation) {
      // full sliding along x: μ Σλ_i v̂_i·x = μ Σλ_i |P_i x| ≈ μΣλ (the tangent planes tilt by
      // at most a/R2 ≈ 0.05: cos ≥ 0.998), no y part (mirror symmetry y → −y)
      EXPECT_NEAR(r.force.x(), kMu * r.contact.traction.sum(), 2e-3 * kMu * kForce);
      EXPECT_LT(std::abs(r.force.y()), 1e-9 * kForce);
    }
  }
}

// Torsion about the COP between the hemisphere (R1) and a rigid ball (R2 = R1): an axisymmetric
// contact. The mesh is symmetric under the half turn about the axis, which maps the torsion
// problem onto itself, so the COP stays on the axis (1e-6 a: the mesh's own asymmetry puts the
// frictionless COP ≈ 4e-7 a off it). τ against two-body Hertz (3π/16)μFa with 1/R = 1/R1 + 1/R2
// within 4 % (the tolerance of newton_surface_test's τ_max), and near the frictionless τ_max:
// the coupling changes a symmetric patch at second order only (< 1 %). τ uses the regularised
// v̂ (|v̂_i| < 1 within ε = 2 % of the patch size of the COR), τ_max of the patch the full arm:
// τ ≤ τ_max, short by O(ε²/a²) = 4e-4 times the share of the few nodes near the COR: checked to
// 10 (ε/a)² = 4e-3. The net force of pure torsion vanishes by the half-turn symmetry; an offset c
// of the COR from the symmetry centre unbalances the nodes within ε of it by ~ μF c/ε, i.e.
// 1e-5 μF for c = 2e-7 a: checked to 1e-4 μF.
TEST(FrictionCoupledSurface, TorsionAgainstABallIsTwoBodyHertz) {
  const double R2 = kR1, R = 1.0 / (1.0 / kR1 + 1.0 / R2);
  const HertzContact hertz =
      hertz_sphere_on_plane(R, kMaterial.youngs_modulus, kMaterial.poissons_ratio, kForce);
  const TetMesh mesh = fingertip(R, 3.0);
  NewtonContactSolver solver(mesh, kMaterial);
  const FrictionCoupledResult r = solve_friction_coupled(
      solver, ball_below(R2), kUp, options(MaterialModel::kLinear), SlidingFriction{});
  print("torsion on a ball", r);
  ASSERT_TRUE(r.converged()) << to_string(r.contact.status) << " after " << r.updates;
  const double a = r.contact.patch.contact_radius;
  const Vec3& cop = r.contact.patch.pressure_center;
  const double tau_hertz = kMu * hertz.max_torque_per_mu;
  std::printf("  COP off axis %.3g a, tau vs two-body Hertz %+.2f %%, vs frictionless %+.3f %%\n",
              std::hypot(cop.x(), cop.y()) / a, 100 * (r.torque / tau_hertz - 1),
              100 * (r.torque / r.frictionless_max_torque - 1));
  EXPECT_LT(std::hypot(cop.x(), cop.y()), 1e-6 * a);
  EXPECT_LT((r.center_of_rotation - cop).norm(), 1e-6 * a);
  EXPECT_NEAR(r.torque / tau_hertz, 1.0, 0.04);
  EXPECT_NEAR(r.torque, r.frictionless_max_torque, 0.01 * r.frictionless_max_torque);
  EXPECT_LE(r.torque, r.contact.patch.max_torque * (1.0 + 1e-12));
  EXPECT_GT(r.torque, (1.0 - 10.0 * 0.02 * 0.02) * r.contact.patch.max_torque);
  EXPECT_LT(r.force.norm(), 1e-4 * kMu * kForce);
}

// Translation along +x: the friction on the finger, −μλ v̂, points along −x. The coupling is the
// finger's own (the rigid body has none), so its sign does not depend on the rigid body: the COP
// moves the same way against a ball as against the plane. On the plane the hemisphere held at its
// base shifts the COP along +x, the sliding direction (2.6 % of a here; the half-space argument
// alone, Johnson's u_z ∝ −(1 − 2ν)Q_x x/ρ², would give −x: the deformation of the finite body,
// which moves the tip's centre of curvature, dominates; docs/fem.md). Against a ball of radius R2
// the contact point lies on the line of the centres of curvature, so a lateral move of the tip's
// centre shifts it by R2/(R1 + R2) = 1/2 of its shift on a plane, and a half-space part scales
// with a (a_ball/a_plane = 0.79): predicted a smaller shift of the same sign. Checked: both along
// +x, |y| ≤ 1e-3 of it (mirror symmetry y → −y; the mesh's own asymmetry puts the frictionless
// COP ≈ 4e-7 a ≈ 2e-5 of the shift off the axis), and 0 < shift_ball / shift_plane < 1
// (measured 0.39, printed).
TEST(FrictionCoupledSurface, TranslationShiftsTheCopLikeThePlane) {
  const double R2 = 0.01;
  const TetMesh mesh = fingertip(1.0 / (1.0 / kR1 + 1.0 / R2), 2.0);
  NewtonContactSolver solver(mesh, kMaterial);
  const NewtonContactOptions o = options(MaterialModel::kLinear);
  const FrictionCoupledResult p =
      solve_friction_coupled(solver, plane_below_pole(), o, translation_along_x());
  const FrictionCoupledResult b =
      solve_friction_coupled(solver, ball_below(R2), kUp, o, translation_along_x());
  print("plane, translation", p);
  print("ball, translation", b);
  ASSERT_TRUE(p.converged());
  ASSERT_TRUE(b.converged());
  const Vec3 sp = p.contact.patch.pressure_center;  // the frictionless COP is on the axis
  const Vec3 sb = b.contact.patch.pressure_center;
  EXPECT_GT(sp.x(), 0.0);
  EXPECT_GT(sb.x(), 0.0);
  EXPECT_LT(std::abs(sp.y()), 1e-3 * std::abs(sp.x()));
  EXPECT_LT(std::abs(sb.y()), 1e-3 * std::abs(sb.x()));
  const double ratio = b.pressure_center_shift / p.pressure_center_shift;
  std::printf("  shift / a: plane %.4g, ball %.4g; shift ball / plane %.3f\n",
              p.pressure_center_shift / p.contact.patch.contact_radius,
              b.pressure_center_shift / b.contact.patch.contact_radius, ratio);
  EXPECT_GT(ratio, 0.0);
  EXPECT_LT(ratio, 1.0);
}

TEST(FrictionCoupledSurface, RejectionsAndNonConvergence) {
  const TetMesh mesh = fingertip(0.005, 2.0);
  NewtonContactSolver solver(mesh, kMaterial);
  const RigidSurface ball = ball_below(0.01);
  NewtonContactOptions o = options(MaterialModel::kLinear);
  {
    NewtonContactOptions bad = o;
    bad.external_load = PointMatrix::Zero(mesh.num_nodes(), 3);
    expect_invalid(
        [&] { solve_friction_coupled(solver, ball, kUp, bad, SlidingFriction{}); },
        {"NewtonContactOptions.external_load", "must be empty", "solve_friction_coupled"});
    bad = o;
    bad.method = ContactMethod::kSmoothed;
    expect_invalid([&] { solve_friction_coupled(solver, ball, kUp, bad, SlidingFriction{}); },
                   {"NewtonContactOptions.method", "sphere", "active_set", "got smoothed"});
    bad = o;
    bad.normal_force = -1.0;
    expect_invalid([&] { solve_friction_coupled(solver, ball, kUp, bad, SlidingFriction{}); },
                   {"normal_force", "-1"});
  }
  SlidingFriction s;
  s.max_updates = 0;
  expect_invalid([&] { solve_friction_coupled(solver, ball, kUp, o, s); },
                 {"SlidingFriction.max_updates", "must be >= 1, got 0"});
  s = SlidingFriction{};
  s.regularization = 0.6;
  expect_invalid([&] { solve_friction_coupled(solver, ball, kUp, o, s); },
                 {"SlidingFriction.regularization", "0.6"});
  s = translation_along_x();
  s.direction = Vec3(0, 0, -2);  // along d: no component in the contact plane
  expect_invalid(
      [&] { solve_friction_coupled(solver, ball, kUp, o, s); },
      {"SlidingFriction.direction", "component across the approach direction", "(0, 0, -2)"});
  expect_invalid(
      [&] {
        solve_friction_coupled(solver, RigidSurface::sphere(Vec3::Zero(), -1.0), kUp, o,
                               SlidingFriction{});
      },
      {"RigidSurface.radius", "-1"});
  expect_invalid([&] { solve_friction_coupled(solver, ball, Vec3::Zero(), o, SlidingFriction{}); },
                 {"approach_direction", "non-zero", "(0, 0, 0)"});
  FrictionCoupledResult empty;
  expect_invalid(
      [&] {
        friction_coupled_force_balance(solver, empty, ball, kUp, kMu, MaterialModel::kLinear);
      },
      {"friction_coupled_force_balance", "nodes"});
  expect_invalid(
      [&] {
        friction_coupled_force_balance(solver, empty, ball, Vec3(0, NAN, 0), kMu,
                                       MaterialModel::kLinear);
      },
      {"friction_coupled_force_balance", "approach_direction"});
  // one update cannot settle the lagged loads: a status with the residual, no patch numbers
  SlidingFriction one = translation_along_x();
  one.max_updates = 1;
  const FrictionCoupledResult r = solve_friction_coupled(solver, ball, kUp, o, one);
  EXPECT_EQ(r.contact.status, SolveStatus::kMaxIterations);
  EXPECT_EQ(r.updates, 1);
  EXPECT_GT(r.load_change, o.tolerance);
  EXPECT_GE(r.contact.residual, r.load_change);
  EXPECT_TRUE(r.contact.patch.nodes.empty());
  EXPECT_EQ(r.torque, 0.0);
  EXPECT_EQ(r.force.norm(), 0.0);
  // a failed frictionless start is passed through (one Newton iteration from rest)
  o.max_iterations = 1;
  const FrictionCoupledResult f =
      solve_friction_coupled(solver, ball, kUp, o, translation_along_x());
  EXPECT_EQ(f.contact.status, SolveStatus::kMaxIterations);
  EXPECT_EQ(f.updates, 0);
  EXPECT_TRUE(f.contact.patch.nodes.empty());
}

}  // namespace
}  // namespace softgrasp::fem
