// Sliding friction that deforms the finger, through the Newton solver (issue 3 item 4):
// solve_friction_coupled against the linear condensed solve, the frictionless solve, the whole
// finger's force and moment balance at ν = 0.49 (ANP) and the non-convergence report.
#include "softgrasp/fem/friction/friction_coupled_newton.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

using ::testing::HasSubstr;

constexpr double kRadius = 0.01;
constexpr double kForce = 0.05;  // a/R ≈ 0.07 at E = 1 MPa: small strain, Hertz regime
constexpr double kMu = 0.5;

// A hemisphere (E = 1 MPa) graded for the Hertz patch at `force`.
TetMesh sphere_mesh(double nu, double elements_across, double force = kForce) {
  SphereFingertipOptions o;
  o.radius = kRadius;
  o.contact_radius = hertz_sphere_on_plane(kRadius, 1e6, nu, force).contact_radius;
  o.elements_across_contact = elements_across;
  o.growth = 0.6;
  return make_sphere_fingertip(o);
}

RigidPlane plane_below_pole() {
  RigidPlane p;
  p.point = Vec3(0, 0, -kRadius);
  p.normal = Vec3::UnitZ();
  return p;
}

SlidingFriction translation_along_x() {
  SlidingFriction s;
  s.kind = SlidingFriction::Kind::kTranslation;
  s.direction = Vec3::UnitX();
  return s;
}

NewtonContactOptions newton_options(MaterialModel model, ElementKind element, double mu,
                                    double force = kForce) {
  NewtonContactOptions o;
  o.normal_force = force;
  o.friction_coefficient = mu;
  o.material_model = model;
  o.element = element;
  return o;
}

double max_abs(const Eigen::VectorXd& v) { return v.lpNorm<Eigen::Infinity>(); }

// Both solvers on one sphere mesh (E = 1 MPa, ν) graded for `force`.
struct SolverPair {
  LinearContactSolver linear;
  NewtonContactSolver newton;
};

SolverPair make_solvers(double nu, double elements_across, double force = kForce) {
  const TetMesh mesh = sphere_mesh(nu, elements_across, force);
  const ElasticMaterial material{1e6, nu};
  return {LinearContactSolver(mesh, material), NewtonContactSolver(mesh, material)};
}

PlaneContactOptions linear_options(double force = kForce) {
  PlaneContactOptions o;
  o.normal_force = force;
  o.friction_coefficient = kMu;
  return o;
}

// Linear material on linear tets: the Newton fixed point (friction as a lagged dead load, one
// warm-started Newton solve per update) and the linear solver's (exact unsymmetric active set per
// update on the condensed flexibility blocks) solve the same equations by different methods.
// Both stop at their tolerances (Newton: force residual and load change ≤ 1e-9 F; slips and COR
// 1e-10): λ, δ, COP, force and τ agree to 1e-6 relative, far above that and far below the
// friction's own effect on λ (checked: the coupled λ differ from the frictionless ones by more
// than 1e-4 F). Torsion on 3 elements across a: on 2 the linear solver's COR ↔ COP iteration
// does not settle within 40 updates.
void expect_linear_solvers_agree(const SlidingFriction& sliding, double elements_across,
                                 const char* what) {
  SolverPair s = make_solvers(0.3, elements_across);
  const PlaneContactOptions lo = linear_options();
  const FrictionCoupledResult a = s.linear.solve(plane_below_pole(), lo, sliding);
  const FrictionCoupledResult b = solve_friction_coupled(
      s.newton, plane_below_pole(),
      newton_options(MaterialModel::kLinear, ElementKind::kLinearTet, kMu), sliding);
  ASSERT_TRUE(a.converged()) << what;
  ASSERT_TRUE(b.converged()) << what << ": " << to_string(b.contact.status) << " after "
                             << b.updates << ", load change " << b.load_change;
  const PlaneContactResult frictionless = s.linear.solve(plane_below_pole(), lo);
  const double effect = max_abs(a.contact.traction - frictionless.traction) / kForce;
  std::printf(
      "%s: linear %d updates, newton %d updates (%d factorizations); COP shift %.4g a, "
      "max |dlambda| / F %.3g, torque %.8g vs %.8g\n",
      what, a.updates, b.updates, b.contact.linear_solves,
      a.pressure_center_shift / a.frictionless_contact_radius, effect, a.torque, b.torque);
  EXPECT_GT(effect, 1e-4);  // the coupling is really there
  const double radius = a.contact.patch.contact_radius;
  EXPECT_EQ(a.contact.patch.nodes, b.contact.patch.nodes);
  EXPECT_LT(max_abs(a.contact.traction - b.contact.traction), 1e-6 * kForce);
  EXPECT_NEAR(a.contact.approach, b.contact.approach, 1e-6 * std::abs(a.contact.approach));
  EXPECT_LT((a.contact.patch.pressure_center - b.contact.patch.pressure_center).norm(),
            1e-6 * radius);
  EXPECT_NEAR(a.pressure_center_shift, b.pressure_center_shift, 1e-6 * radius);
  EXPECT_LT((a.force - b.force).norm(), 1e-6 * kMu * kForce);
  EXPECT_NEAR(a.torque, b.torque, 1e-6 * a.contact.patch.max_torque);
  EXPECT_NEAR(a.contact.patch.max_torque, b.contact.patch.max_torque,
              1e-6 * a.contact.patch.max_torque);
  EXPECT_EQ(a.sticking_node, b.sticking_node);
}

TEST(FrictionCoupledNewton, LinearMaterialMatchesTheLinearSolverInTranslation) {
  expect_linear_solvers_agree(translation_along_x(), 2.0, "translation");
}

TEST(FrictionCoupledNewton, LinearMaterialMatchesTheLinearSolverInTorsionAboutTheCop) {
  expect_linear_solvers_agree(SlidingFriction{}, 3.0, "torsion");
}

// μ = 0: no friction load, so the first update's warm-started solve is already converged and the
// result is the frictionless Newton solve (neo-Hookean), to its round-off.
TEST(FrictionCoupledNewton, NoFrictionIsTheFrictionlessSolve) {
  const TetMesh mesh = sphere_mesh(0.3, 2.0);
  NewtonContactSolver solver(mesh, ElasticMaterial{1e6, 0.3});
  const NewtonContactOptions o =
      newton_options(MaterialModel::kNeoHookean, ElementKind::kLinearTet, 0.0);
  const PlaneContactResult plain = solver.solve(plane_below_pole(), o);
  ASSERT_EQ(plain.status, SolveStatus::kConverged);
  const FrictionCoupledResult r =
      solve_friction_coupled(solver, plane_below_pole(), o, translation_along_x());
  ASSERT_TRUE(r.converged()) << to_string(r.contact.status);
  EXPECT_EQ(r.updates, 1);
  EXPECT_EQ(r.contact.patch.nodes, plain.patch.nodes);
  EXPECT_LT(max_abs(r.contact.traction - plain.traction), 1e-12 * kForce);
  EXPECT_NEAR(r.contact.approach, plain.approach, 1e-12 * std::abs(plain.approach));
  EXPECT_LT(r.pressure_center_shift, 1e-12 * kRadius);
  EXPECT_EQ(r.force.norm(), 0.0);
  EXPECT_EQ(r.load_change, 0.0);
}

// Neo-Hookean at a/R ≈ 0.07: torsion about the COP (coupled τ_max, patch radius) stays within
// 1 % of the linear coupled result on the same mesh (measured +0.04 %, +0.14 %). The COP shift of
// translation is itself a small coupling effect (2.5 % of a), and its finite-strain correction is
// first order in the strain: measured +13 % at a/R = 0.07, +4 % at 0.033, +1.9 % at 0.015 —
// checked here as 0.05 N (< 20 %) against 0.0005 N (< 3 %, and smaller).
TEST(FrictionCoupledNewton, NeoHookeanAtSmallForceIsNearTheLinearCoupledResult) {
  SolverPair s = make_solvers(0.3, 3.0);
  const FrictionCoupledResult a =
      s.linear.solve(plane_below_pole(), linear_options(), SlidingFriction{});
  const FrictionCoupledResult b = solve_friction_coupled(
      s.newton, plane_below_pole(),
      newton_options(MaterialModel::kNeoHookean, ElementKind::kLinearTet, kMu), SlidingFriction{});
  ASSERT_TRUE(a.converged());
  ASSERT_TRUE(b.converged()) << to_string(b.contact.status) << " after " << b.updates;
  std::printf("torsion: linear tau %.6g a %.6g; neo-Hookean tau %.6g a %.6g (%d updates)\n",
              a.torque, a.contact.patch.contact_radius, b.torque, b.contact.patch.contact_radius,
              b.updates);
  EXPECT_NEAR(b.torque, a.torque, 0.01 * a.torque);
  EXPECT_NEAR(b.contact.patch.contact_radius, a.contact.patch.contact_radius,
              0.01 * a.contact.patch.contact_radius);
  // translation: the neo-Hookean / linear ratio of the COP shift at two forces (own meshes)
  const auto shift_ratio = [](double force) {
    SolverPair p = make_solvers(0.3, 2.0, force);
    const FrictionCoupledResult at =
        p.linear.solve(plane_below_pole(), linear_options(force), translation_along_x());
    const FrictionCoupledResult bt = solve_friction_coupled(
        p.newton, plane_below_pole(),
        newton_options(MaterialModel::kNeoHookean, ElementKind::kLinearTet, kMu, force),
        translation_along_x());
    EXPECT_TRUE(at.converged());
    EXPECT_TRUE(bt.converged()) << to_string(bt.contact.status) << " after " << bt.updates;
    EXPECT_NEAR(bt.force.x(), kMu * force, 1e-9 * force);  // full sliding: μF along +x
    std::printf("translation at %g N: COP shift linear %.6g, neo-Hookean %.6g (m)\n", force,
                at.pressure_center_shift, bt.pressure_center_shift);
    return bt.pressure_center_shift / at.pressure_center_shift;
  };
  const double large = shift_ratio(kForce);
  const double small = shift_ratio(0.01 * kForce);
  EXPECT_NEAR(large, 1.0, 0.2);
  EXPECT_NEAR(small, 1.0, 0.03);
  EXPECT_LT(std::abs(small - 1.0), 0.5 * std::abs(large - 1.0));
}

// Nearly incompressible (ν = 0.49) neo-Hookean on ANP tets, sliding along x: the whole finger's
// force balance (reactions from the re-evaluated internal forces at the fixed nodes against
// Σλ(m − μv̂)) and moment balance (Σ x × f over the deformed body: the neo-Hookean internal forces
// carry no net moment), complementarity on every candidate and Σλ = F. Tolerances: the Newton
// force residual is ≤ 1e-9 F per DoF and the loads lag by ≤ 1e-9 F per node, but Newton's last
// step is quadratic and the last update leaves the loads unchanged, so the imbalance sits at
// round-off (measured 7e-12 F and 2e-12 F R); 1e-9 is the Newton tolerance, far below a missing
// friction term (μF = 0.5 F).
TEST(FrictionCoupledNewton, NearlyIncompressibleAnpBalancesForcesAndMoments) {
  const double nu = 0.49;
  const TetMesh mesh = sphere_mesh(nu, 2.0);
  const ElasticMaterial material{1e6, nu};
  NewtonContactSolver solver(mesh, material);
  const NewtonContactOptions o =
      newton_options(MaterialModel::kNeoHookean, ElementKind::kAveragedNodalPressure, kMu);
  const FrictionCoupledResult r =
      solve_friction_coupled(solver, plane_below_pole(), o, translation_along_x());
  ASSERT_TRUE(r.converged()) << to_string(r.contact.status) << " after " << r.updates;
  EXPECT_EQ(r.contact.element, ElementKind::kAveragedNodalPressure);
  std::printf("ANP nu 0.49: %d updates, %d factorizations, COP shift %.4g a\n", r.updates,
              r.contact.linear_solves, r.pressure_center_shift / r.frictionless_contact_radius);
  const Vec3 m = Vec3::UnitZ();
  const double balance =
      friction_coupled_force_balance(solver, r, m, kMu, MaterialModel::kNeoHookean);
  EXPECT_LT(balance, 1e-9);
  // moment about the origin: reactions (internal forces at the fixed nodes) + applied loads
  const Eigen::Index n = mesh.num_nodes();
  Eigen::VectorXd u(3 * n);
  for (Eigen::Index i = 0; i < n; ++i) u.segment<3>(3 * i) = r.contact.displacement.row(i);
  const BodyResponse body =
      compute_body_response(mesh, solver.material_field(), MaterialModel::kNeoHookean,
                            ElementKind::kAveragedNodalPressure, u, false);
  ASSERT_TRUE(body.valid);
  Vec3 moment = Vec3::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3 x = mesh.nodes().row(i).transpose() + u.segment<3>(3 * i);
    const Vec3 f =
        mesh.is_fixed(static_cast<int>(i))
            ? Vec3(body.force.segment<3>(3 * i))
            : Vec3(r.contact.traction(i) * (m - kMu * r.slip_direction.row(i).transpose()));
    moment += x.cross(f);
  }
  std::printf("force balance %.3g, moment balance %.3g F R\n", balance,
              moment.norm() / (kForce * kRadius));
  EXPECT_LT(moment.norm(), 1e-9 * kForce * kRadius);
  // complementarity and the prescribed force
  EXPECT_NEAR(r.contact.traction.sum(), kForce, 1e-9 * kForce);
  const double gap_tol = 1e-9 * std::abs(r.contact.approach);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (mesh.is_fixed(static_cast<int>(i))) continue;
    EXPECT_GE(r.contact.traction(i), 0.0) << i;
    EXPECT_GE(r.contact.gap(i), -gap_tol) << i;
    EXPECT_LT(std::abs(r.contact.traction(i) * r.contact.gap(i)), gap_tol * kForce) << i;
  }
  EXPECT_NEAR(r.force.x(), kMu * kForce, 1e-9 * kForce);
  EXPECT_NEAR(r.force.y(), 0.0, 1e-9 * kForce);
}

// Non-convergence is a status with a residual: one update cannot settle the lagged loads (the
// first solve moves λ); a Newton failure of the frictionless start is passed through.
TEST(FrictionCoupledNewton, NonConvergenceIsAStatusWithItsResidual) {
  const TetMesh mesh = sphere_mesh(0.3, 2.0);
  NewtonContactSolver solver(mesh, ElasticMaterial{1e6, 0.3});
  NewtonContactOptions o = newton_options(MaterialModel::kNeoHookean, ElementKind::kLinearTet, kMu);
  SlidingFriction one = translation_along_x();
  one.max_updates = 1;
  const FrictionCoupledResult r = solve_friction_coupled(solver, plane_below_pole(), o, one);
  EXPECT_FALSE(r.converged());
  EXPECT_EQ(r.contact.status, SolveStatus::kMaxIterations);
  EXPECT_EQ(r.updates, 1);
  EXPECT_GT(r.load_change, o.tolerance);
  EXPECT_GE(r.contact.residual, r.load_change);
  EXPECT_TRUE(r.contact.patch.nodes.empty());
  EXPECT_EQ(r.torque, 0.0);
  EXPECT_EQ(r.force.norm(), 0.0);
  o.max_iterations = 1;  // the frictionless start cannot converge in one Newton iteration
  const FrictionCoupledResult f =
      solve_friction_coupled(solver, plane_below_pole(), o, translation_along_x());
  EXPECT_EQ(f.contact.status, SolveStatus::kMaxIterations);
  EXPECT_EQ(f.updates, 0);
  EXPECT_GT(f.contact.residual, o.tolerance);
  EXPECT_TRUE(f.contact.patch.nodes.empty());
}

TEST(FrictionCoupledNewton, RejectsBadInput) {
  const TetMesh mesh = sphere_mesh(0.3, 2.0);
  NewtonContactSolver solver(mesh, ElasticMaterial{1e6, 0.3});
  NewtonContactOptions o = newton_options(MaterialModel::kLinear, ElementKind::kLinearTet, kMu);
  o.external_load = PointMatrix::Zero(mesh.num_nodes(), 3);
  EXPECT_THAT([&] { solve_friction_coupled(solver, plane_below_pole(), o, SlidingFriction{}); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr(
                  "NewtonContactOptions.external_load: must be empty for solve_friction_coupled")));
  o.external_load.resize(0, 3);
  SlidingFriction s;
  s.max_updates = 0;
  EXPECT_THAT(
      [&] { solve_friction_coupled(solver, plane_below_pole(), o, s); },
      ::testing::ThrowsMessage<InvalidInput>(HasSubstr("max_updates: must be >= 1, got 0")));
  o.normal_force = -1.0;
  EXPECT_THAT([&] { solve_friction_coupled(solver, plane_below_pole(), o, SlidingFriction{}); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("normal_force: must be > 0")));
  FrictionCoupledResult empty;
  EXPECT_THAT(
      [&] {
        friction_coupled_force_balance(solver, empty, Vec3::UnitZ(), kMu, MaterialModel::kLinear);
      },
      ::testing::ThrowsMessage<InvalidInput>(HasSubstr("friction_coupled_force_balance")));
}

}  // namespace
}  // namespace softgrasp::fem
