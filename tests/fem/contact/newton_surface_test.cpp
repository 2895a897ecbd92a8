// NewtonContactSolver::solve(RigidSurface, d, NewtonContactOptions): curved rigid bodies in the
// Newton (neo-Hookean / ANP) contact solver, against the condensed linear curved solve, Hertz and
// the plane solve.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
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

RigidSurface ball_below(double R2) { return RigidSurface::sphere(Vec3(0, 0, -kR1 - R2), R2); }

void print(const char* what, const PlaneContactResult& r) {
  std::printf(
      "%s: %s, %d iterations, %d factorizations, residual %.1e, delta %.5f mm, a %.4f mm, %zu "
      "contact nodes, tau_max %.4e N m, %.2f s\n",
      what, to_string(r.status), r.iterations, r.linear_solves, r.residual, 1e3 * r.approach,
      1e3 * r.patch.contact_radius, r.patch.nodes.size(), r.patch.max_torque, r.solve_seconds);
}

// What every converged curved Newton solution satisfies: the force along d, no penetration,
// complementarity, contact forces along the surface normal at each node's closest point.
void expect_exact_contact(const PlaneContactResult& r, const TetMesh& mesh,
                          const RigidSurface& surface, const Vec3& d, double force) {
  ASSERT_EQ(r.status, SolveStatus::kConverged) << to_string(r.status);
  const double delta = std::abs(r.approach);
  Vec3 resultant = Vec3::Zero();
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i)
    resultant += r.traction(i) * r.contact_normal.row(i).transpose();
  // Σλ_i (m_i·d) = F is the δ row of the reduced gradient, converged to tolerance 1e-9 F
  EXPECT_NEAR(resultant.dot(d), force, 1e-9 * force);
  EXPECT_NEAR(r.patch.normal_force, r.traction.sum(), 1e-12 * force);
  EXPECT_LT(r.residual, 1e-9);
  for (int i : mesh.boundary_nodes()) {
    if (mesh.is_fixed(i)) continue;
    const Vec3 x = mesh.nodes().row(i).transpose() + r.displacement.row(i).transpose();
    const SurfacePoint sp = closest_surface_point(surface, x - r.approach * d);
    // the reported gap is the true φ; active nodes are projected onto the surface exactly, so
    // only round-off of φ (1e-16 of the 2 cm coordinates) remains on them
    EXPECT_NEAR(sp.signed_distance, r.gap(i), 1e-12 * delta);
    EXPECT_GE(r.gap(i), -1e-9 * delta) << "node " << i;
    EXPECT_GE(r.traction(i), 0.0) << "node " << i;
    if (r.traction(i) > 0.0) {
      EXPECT_LE(std::abs(r.gap(i)), 1e-9 * delta) << "node " << i;
      EXPECT_LT((r.contact_normal.row(i).transpose() - sp.normal).norm(), 1e-9) << i;
    }
    EXPECT_EQ(r.in_contact[static_cast<std::size_t>(i)] != 0, r.traction(i) > 0.0) << i;
  }
}

// Equilibrium of a linear-material solution with the linear solver's K: on free DoFs
// K u = Σλ_i m_i e_i + f_ext, and the fixed nodes' reactions carry the contact resultant.
void expect_linear_equilibrium(const PlaneContactResult& r, const LinearContactSolver& linear,
                               double force, const PointMatrix& f_ext = {}) {
  const TetMesh& mesh = linear.mesh();
  Eigen::VectorXd u(3 * mesh.num_nodes());
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i)
    u.segment<3>(3 * i) = r.displacement.row(i).transpose();
  const Eigen::VectorXd Ku = linear.stiffness() * u;
  double worst = 0.0;
  Vec3 reaction = Vec3::Zero(), loads = Vec3::Zero();
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    Vec3 f = r.traction(i) * r.contact_normal.row(i).transpose();
    if (f_ext.size() > 0) f += f_ext.row(i).transpose();
    if (mesh.is_fixed(static_cast<int>(i))) {
      reaction -= Ku.segment<3>(3 * i);
    } else {
      loads += f;
      worst = std::max(worst, (Ku.segment<3>(3 * i) - f).lpNorm<Eigen::Infinity>());
    }
  }
  // the Newton residual is ≤ 1e-9 F per reduced DoF; the tangential rows of tied nodes are
  // rotated by their frames (norm-preserving), so 1e-8 F leaves room for the rotation
  EXPECT_LT(worst, 1e-8 * force);
  EXPECT_LT((reaction - loads).norm(), 1e-7 * force);
}

// Linear material on linear tets: the Newton solve and the condensed sequential-linearisation
// solve solve the same discrete problem (g_i = φ = 0 and K u = Σλ m on the same set, F =
// Σλ(m·d)), so they must agree to their tolerances (1e-9 F and 1e-10 in the normals).
TEST(FemNewtonSurface, LinearNewtonEqualsTheCondensedCurvedSolve) {
  const double force = 0.03, R2 = 0.01, R = 1.0 / (1.0 / kR1 + 1.0 / R2);
  const double a =
      hertz_sphere_on_plane(R, kMaterial.youngs_modulus, kMaterial.poissons_ratio, force)
          .contact_radius;
  const TetMesh mesh = fingertip(a, 2.0);
  LinearContactSolver linear(mesh, kMaterial);
  NewtonContactSolver newton(mesh, kMaterial);
  NewtonContactOptions no;
  no.normal_force = force;
  no.friction_coefficient = 0.5;
  no.material_model = MaterialModel::kLinear;
  SurfaceContactOptions lo;
  lo.normal_force = force;
  lo.friction_coefficient = 0.5;
  lo.approach_direction = kUp;
  const RigidSurface ball = ball_below(R2);
  const RigidSurface cylinder = RigidSurface::cylinder(Vec3(0, 0, -kR1 - R2), Vec3::UnitX(), R2);
  for (const RigidSurface& body : {ball, cylinder}) {
    const PlaneContactResult ref = linear.solve(body, lo);
    const PlaneContactResult r = newton.solve(body, kUp, no);
    print(to_string(body.shape), r);
    ASSERT_EQ(ref.status, SolveStatus::kConverged);
    expect_exact_contact(r, mesh, body, kUp, force);
    expect_linear_equilibrium(r, linear, force);
    EXPECT_EQ(r.element, ElementKind::kLinearTet);
    EXPECT_EQ(r.patch.nodes, ref.patch.nodes);
    EXPECT_NEAR(r.approach, ref.approach, 1e-7 * ref.approach);
    double dlam = 0.0;
    for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i)
      dlam = std::max(dlam, std::abs(r.traction(i) - ref.traction(i)));
    EXPECT_LT(dlam, 1e-7 * force);
    EXPECT_NEAR(r.patch.area, ref.patch.area, 1e-6 * ref.patch.area);
    EXPECT_NEAR(r.patch.max_torque, ref.patch.max_torque, 1e-6 * ref.patch.max_torque);
    EXPECT_GE(r.linearizations, 1);
  }
}

// A RigidSurface::plane is the plane solve: the same doubles when d is the plane's normal; an
// oblique d moves the plane by δ (m·d) and prescribes F = Σλ (m·d).
TEST(FemNewtonSurface, PlaneIsThePlaneSolve) {
  const double force = 0.02;
  const TetMesh mesh = fingertip(
      hertz_sphere_on_plane(kR1, kMaterial.youngs_modulus, kMaterial.poissons_ratio, force)
          .contact_radius,
      2.0);
  NewtonContactSolver newton(mesh, kMaterial);
  RigidPlane plane;
  plane.point = Vec3(0, 0, -kR1);
  NewtonContactOptions no;
  no.normal_force = force;
  const PlaneContactResult ref = newton.solve(plane, no);  // neo-Hookean
  ASSERT_EQ(ref.status, SolveStatus::kConverged);
  const PlaneContactResult r = newton.solve(RigidSurface::plane(plane), kUp, no);
  ASSERT_EQ(r.status, SolveStatus::kConverged);
  EXPECT_EQ(r.approach, ref.approach);
  EXPECT_TRUE(r.traction == ref.traction);
  EXPECT_TRUE(r.displacement == ref.displacement);
  EXPECT_EQ(r.patch.area, ref.patch.area);
  EXPECT_EQ(r.patch.max_torque, ref.patch.max_torque);
  ASSERT_EQ(r.contact_normal.rows(), mesh.num_nodes());
  EXPECT_TRUE(Vec3(r.contact_normal.row(0).transpose()) == kUp);
  // oblique approach at 30°: Σλ (m·d) = F and δ (m·d) = the plane's advance
  const Vec3 d = Vec3(std::sin(std::numbers::pi / 6), 0, std::cos(std::numbers::pi / 6));
  NewtonContactOptions oo = no;
  oo.normal_force = force * d.z();  // so that Σλ = force
  const PlaneContactResult tilted = newton.solve(RigidSurface::plane(plane), d, oo);
  ASSERT_EQ(tilted.status, SolveStatus::kConverged);
  // (the plane solve at F/(m·d) = force, up to one rounding of the force: converged to 1e-9 F)
  EXPECT_NEAR(tilted.traction.sum() * d.z(), oo.normal_force, 1e-9 * force);
  EXPECT_NEAR(tilted.approach * d.z(), ref.approach, 1e-8 * ref.approach);
  EXPECT_NEAR(tilted.patch.e_z,
              tilted.patch.max_torque / (no.friction_coefficient * oo.normal_force), 1e-15);
}

// Neo-Hookean at a small load is linear to O(strain): a/R2 ≈ 0.045 against the 10 mm ball.
// Neo-Hookean vs linear on the plane at a/R ≈ 0.04 differed by 0.1 % (docs/fem.md): 1 % here.
// The two-body Hertz check: a within 3 % (the linear curved test's tolerance, docs/fem.md: −0.8
// to −1.4 % on this mesh family, the large-strain correction O(a/R) ≈ 0.1 % on top), τ_max 4 %.
TEST(FemNewtonSurface, NeoHookeanBallMatchesLinearAndTwoBodyHertz) {
  const double force = 0.03, R2 = 0.01, R = 1.0 / (1.0 / kR1 + 1.0 / R2), mu = 0.5;
  const HertzContact hertz =
      hertz_sphere_on_plane(R, kMaterial.youngs_modulus, kMaterial.poissons_ratio, force);
  const TetMesh mesh = fingertip(hertz.contact_radius, 4.0, 1.0);
  NewtonContactSolver newton(mesh, kMaterial);
  NewtonContactOptions no;
  no.normal_force = force;
  no.friction_coefficient = mu;
  const RigidSurface ball = ball_below(R2);
  const PlaneContactResult nh = newton.solve(ball, kUp, no);
  // the linear reference: the condensed curved solve (= the linear Newton solve, test above)
  LinearContactSolver linear(mesh, kMaterial);
  SurfaceContactOptions lo;
  lo.normal_force = force;
  lo.friction_coefficient = mu;
  const PlaneContactResult lin = linear.solve(ball, lo);
  print("neo-Hookean ball", nh);
  print("linear ball", lin);
  expect_exact_contact(nh, mesh, ball, kUp, force);
  ASSERT_EQ(lin.status, SolveStatus::kConverged);
  EXPECT_NEAR(nh.approach / lin.approach, 1.0, 0.01);
  EXPECT_NEAR(nh.patch.contact_radius / lin.patch.contact_radius, 1.0, 0.01);
  EXPECT_NEAR(nh.patch.max_torque / lin.patch.max_torque, 1.0, 0.01);
  std::printf("neo-Hookean vs two-body Hertz: a %+.2f %%, tau_max %+.2f %%\n",
              100 * (nh.patch.contact_radius / hertz.contact_radius - 1),
              100 * (nh.patch.max_torque / (mu * hertz.max_torque_per_mu) - 1));
  // measured a −1.8 %, τ_max −3.0 % (this mesh grows faster away from the patch, growth 1 vs
  // the linear curved test's 0.35, where τ_max is −2.0 %): a at the 3 % target, τ_max at 4 %
  EXPECT_NEAR(nh.patch.contact_radius / hertz.contact_radius, 1.0, 0.03);
  EXPECT_NEAR(nh.patch.max_torque / (mu * hertz.max_torque_per_mu), 1.0, 0.04);
  // warm start: from the 0.6 F solution to F gives the solve from rest (both converged to
  // 1e-9 F: δ to 1e-7)
  NewtonContactOptions wo;
  wo.normal_force = 0.6 * force;
  wo.friction_coefficient = mu;
  const PlaneContactResult part = newton.solve(ball, kUp, wo);
  ASSERT_EQ(part.status, SolveStatus::kConverged);
  wo.normal_force = force;
  wo.warm_start = &part;
  const PlaneContactResult warm = newton.solve(ball, kUp, wo);
  expect_exact_contact(warm, mesh, ball, kUp, force);
  EXPECT_EQ(warm.patch.nodes, nh.patch.nodes);
  EXPECT_NEAR(warm.approach, nh.approach, 1e-7 * nh.approach);
}

// ν = 0.49: linear tets lock (the condensed solve's a is ≥ 5 % short), the ANP element (kAuto)
// does not. On the plane the ANP Hertz radius is −0.8 % at 3 elements across a (docs/fem.md,
// FemLockingHertz); the curved solve adds its −1 % plateau: 4 % against two-body Hertz.
TEST(FemNewtonSurface, AnpAgainstABallDoesNotLock) {
  const ElasticMaterial rubber{1.0e6, 0.49};
  const double force = 0.03, R2 = 0.01, R = 1.0 / (1.0 / kR1 + 1.0 / R2), mu = 0.5;
  const HertzContact hertz =
      hertz_sphere_on_plane(R, rubber.youngs_modulus, rubber.poissons_ratio, force);
  const TetMesh mesh = fingertip(hertz.contact_radius, 3.0);
  NewtonContactSolver newton(mesh, rubber);
  NewtonContactOptions no;
  no.normal_force = force;
  no.friction_coefficient = mu;
  no.material_model = MaterialModel::kLinear;
  const RigidSurface ball = ball_below(R2);
  const PlaneContactResult anp = newton.solve(ball, kUp, no);
  print("ANP ball, nu 0.49", anp);
  expect_exact_contact(anp, mesh, ball, kUp, force);
  EXPECT_EQ(anp.element, ElementKind::kAveragedNodalPressure);
  EXPECT_TRUE(anp.warning.empty());
  LinearContactSolver linear(mesh, rubber);
  SurfaceContactOptions lo;
  lo.normal_force = force;
  lo.friction_coefficient = mu;
  const PlaneContactResult tets = linear.solve(ball, lo);
  ASSERT_EQ(tets.status, SolveStatus::kConverged);
  std::printf("nu 0.49 vs two-body Hertz: ANP a %+.2f %%, tau %+.2f %%; linear tets a %+.2f %%\n",
              100 * (anp.patch.contact_radius / hertz.contact_radius - 1),
              100 * (anp.patch.max_torque / (mu * hertz.max_torque_per_mu) - 1),
              100 * (tets.patch.contact_radius / hertz.contact_radius - 1));
  EXPECT_NEAR(anp.patch.contact_radius / hertz.contact_radius, 1.0, 0.04);
  EXPECT_NEAR(anp.patch.max_torque / (mu * hertz.max_torque_per_mu), 1.0, 0.04);
  EXPECT_LT(tets.patch.contact_radius, 0.95 * hertz.contact_radius);
}

// Dead loads (external_load) enter the curved solve as in the plane solve: K u = Σλ m + f_ext.
TEST(FemNewtonSurface, ExternalLoadIsInEquilibrium) {
  const double force = 0.02;
  const TetMesh mesh = fingertip(
      hertz_sphere_on_plane(0.005, kMaterial.youngs_modulus, kMaterial.poissons_ratio, force)
          .contact_radius,
      2.0);
  NewtonContactSolver newton(mesh, kMaterial);
  LinearContactSolver linear(mesh, kMaterial);
  NewtonContactOptions no;
  no.normal_force = force;
  no.material_model = MaterialModel::kLinear;
  // a sideways pull of 1e-7 N on every free boundary node (≈ 1 % of F in all)
  PointMatrix load = PointMatrix::Zero(mesh.num_nodes(), 3);
  for (int i : mesh.boundary_nodes()) {
    if (!mesh.is_fixed(i)) load(i, 0) = 1e-7;
  }
  no.external_load = load;
  const RigidSurface ball = ball_below(0.01);
  const PlaneContactResult r = newton.solve(ball, kUp, no);
  expect_exact_contact(r, mesh, ball, kUp, force);
  expect_linear_equilibrium(r, linear, force, load);
}

TEST(FemNewtonSurface, RejectionsAndNonConvergence) {
  NewtonContactSolver newton(fingertip(hertz_sphere_on_plane(0.005, kMaterial.youngs_modulus,
                                                             kMaterial.poissons_ratio, 0.02)
                                           .contact_radius,
                                       2.0),
                             kMaterial);
  const RigidSurface ball = ball_below(0.01);
  NewtonContactOptions no;
  no.normal_force = 0.02;
  no.material_model = MaterialModel::kLinear;
  expect_invalid([&] { newton.solve(RigidSurface::sphere(Vec3::Zero(), -1.0), kUp, no); },
                 {"RigidSurface.radius", "-1"});
  expect_invalid([&] { newton.solve(ball, Vec3::Zero(), no); },
                 {"approach_direction", "non-zero", "(0, 0, 0)"});
  expect_invalid([&] { newton.solve(ball, Vec3(NAN, 0, 1), no); }, {"approach_direction"});
  RigidPlane plane;
  plane.point = Vec3(0, 0, -kR1);
  expect_invalid([&] { newton.solve(RigidSurface::plane(plane), Vec3::UnitX(), no); },
                 {"approach_direction", "m·d = 0"});
  {
    NewtonContactOptions bad = no;
    bad.normal_force = -1.0;
    expect_invalid([&] { newton.solve(ball, kUp, bad); }, {"normal_force", "-1"});
    bad = no;
    bad.tolerance = 0.0;
    expect_invalid([&] { newton.solve(ball, kUp, bad); }, {"tolerance"});
    bad = no;
    bad.external_load = PointMatrix::Zero(3, 3);
    expect_invalid([&] { newton.solve(ball, kUp, bad); }, {"external_load", "3 x 3"});
    PlaneContactResult not_converged;
    bad = no;
    bad.warm_start = &not_converged;
    expect_invalid([&] { newton.solve(ball, kUp, bad); }, {"warm_start", "max_iterations"});
  }
  // one iteration cannot converge from rest: a status, no patch numbers
  no.max_iterations = 1;
  const PlaneContactResult r = newton.solve(ball, kUp, no);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations);
  EXPECT_TRUE(r.patch.nodes.empty());
  EXPECT_EQ(r.patch.area, 0.0);
}

}  // namespace
}  // namespace softgrasp::fem
