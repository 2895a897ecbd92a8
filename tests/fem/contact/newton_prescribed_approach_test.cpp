// Prescribed approach (issue 3 item 4) in the condensed curved solve
// (SurfaceContactOptions::approach) and the Newton solver (NewtonContactOptions::approach: planes
// and RigidSurfaces, active set and smoothed eq. 7, linear and neo-Hookean): the force a solve at
// F finds gives back F at its approach, the two solvers agree, Hertz's F ∝ δ^{3/2}, and every
// rejection.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/friction/friction_coupled.hpp"
#include "softgrasp/fem/friction/friction_coupled_newton.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

using testing::expect_invalid;

constexpr double kR1 = 0.01;  // fingertip radius R1 = 10 mm, pole at (0, 0, −R1)
constexpr double kR2 = 0.01;  // the rigid ball's radius
const ElasticMaterial kMaterial{1.0e6, 0.3};
const Vec3 kUp = Vec3::UnitZ();  // the rigid bodies move up toward the pole

double e_star() { return kMaterial.youngs_modulus / (1.0 - std::pow(kMaterial.poissons_ratio, 2)); }
// 1/R = 1/R1 + 1/R2 (REFERENCES §3)
double ball_radius() { return 1.0 / (1.0 / kR1 + 1.0 / kR2); }

// hemisphere graded for the Hertz contact radius of `force` against a body of two-body radius R
TetMesh fingertip(double force, double R, double across = 2.5) {
  SphereFingertipOptions o;
  o.radius = kR1;
  o.contact_radius =
      hertz_sphere_on_plane(R, kMaterial.youngs_modulus, kMaterial.poissons_ratio, force)
          .contact_radius;
  o.elements_across_contact = across;
  o.growth = 0.6;
  return make_sphere_fingertip(o);
}

RigidPlane plane_below_pole() { return RigidPlane{Vec3(0, 0, -kR1), Vec3::UnitZ()}; }
RigidSurface ball_below() { return RigidSurface::sphere(Vec3(0, 0, -kR1 - kR2), kR2); }

void print(const char* what, const PlaneContactResult& r) {
  std::printf(
      "%s: %s, %d iterations, %d factorizations, residual %.1e, delta %.6f mm, F %.6f N, "
      "%zu contact nodes, %.2f s\n",
      what, to_string(r.status), r.iterations, r.linear_solves, r.residual, 1e3 * r.approach,
      r.patch.normal_force, r.patch.nodes.size(), r.solve_seconds);
}

// The force along d a result carries: Σλ_i (m_i·d); a plane result has no per-node normals
// (m·d = 1 for d = m).
double force_along(const PlaneContactResult& r, const Vec3& d) {
  if (r.contact_normal.rows() == 0) return r.traction.sum();
  double f = 0.0;
  for (Eigen::Index i = 0; i < r.traction.size(); ++i)
    f += r.traction(i) * r.contact_normal.row(i).dot(d.transpose());
  return f;
}

// The round trip: `back` solved at the approach `ref` found under force F. Same mesh, same
// equations: δ is held exactly, and F, the contact set and λ come back to the solvers'
// convergence level `rel` (relative to F), stated by each caller.
// patch.normal_force sums λ over the patch; the smoothed eq. (7) also puts ~1e-7 F on nodes off
// it (measured 8e-8 F), the active set nothing (round-off: 1e-12 F).
void expect_round_trip(const PlaneContactResult& ref, const PlaneContactResult& back, double F,
                       const Vec3& d, double rel, double mu, bool smoothed = false) {
  ASSERT_EQ(ref.status, SolveStatus::kConverged) << to_string(ref.status);
  ASSERT_EQ(back.status, SolveStatus::kConverged) << to_string(back.status);
  EXPECT_EQ(back.approach, ref.approach);  // given, not solved for
  EXPECT_NEAR(force_along(back, d), F, rel * F);
  EXPECT_NEAR(back.patch.normal_force, back.traction.sum(), (smoothed ? 1e-6 : 1e-12) * F);
  EXPECT_EQ(back.patch.nodes, ref.patch.nodes);
  EXPECT_LT((back.traction - ref.traction).lpNorm<Eigen::Infinity>(), rel * F);
  // the patch is measured with the resulting force: e_z = τ_max / (μ F), F = Σλ_i (m_i·d)
  EXPECT_NEAR(back.patch.e_z, back.patch.max_torque / (mu * force_along(back, d)),
              1e-12 * back.patch.e_z);
  EXPECT_LT(back.residual, 1e-8);
}

// ---- touch_approach: closed forms ----

TEST(FemPrescribedApproach, TouchApproachClosedForms) {
  // plane z = 0 moved along d at angle θ from its normal: φ(x)/cos θ
  const RigidSurface plane = RigidSurface::plane(RigidPlane{Vec3::Zero(), Vec3::UnitZ()});
  const double th = 0.3;
  EXPECT_NEAR(touch_approach(plane, Vec3(std::sin(th), 0, std::cos(th)), Vec3(5, 1, 2)),
              2.0 / std::cos(th), 1e-15);
  EXPECT_EQ(touch_approach(plane, Vec3::UnitX(), Vec3(0, 0, 2)),
            std::numeric_limits<double>::infinity());  // moving along the plane
  // unit ball about the origin moved along z: |(x, y, z − δ)| = 1 → δ = z − √(1 − x² − y²)
  const RigidSurface ball = RigidSurface::sphere(Vec3::Zero(), 1.0);
  EXPECT_NEAR(touch_approach(ball, kUp, Vec3(0, 0, 3)), 2.0, 1e-15);
  EXPECT_NEAR(touch_approach(ball, kUp, Vec3(0.6, 0, 3)), 2.2, 1e-15);
  EXPECT_NEAR(touch_approach(ball, kUp, Vec3(0, 0, 0.5)), -0.5, 1e-15);  // inside: entry behind
  EXPECT_EQ(touch_approach(ball, kUp, Vec3(2, 0, 3)), std::numeric_limits<double>::infinity());
  // behind the ball (roots −4 and −2): it moves away
  EXPECT_EQ(touch_approach(ball, kUp, Vec3(0, 0, -3)), std::numeric_limits<double>::infinity());
  // unit cylinder along x: the axial coordinate does not matter; along the axis, never
  const RigidSurface cyl = RigidSurface::cylinder(Vec3::Zero(), Vec3::UnitX(), 1.0);
  EXPECT_NEAR(touch_approach(cyl, kUp, Vec3(5, 0.6, 3)), 2.2, 1e-15);
  EXPECT_EQ(touch_approach(cyl, Vec3::UnitX(), Vec3(0, 0, 3)),
            std::numeric_limits<double>::infinity());
}

// ---- the condensed curved solve (LinearContactSolver, SurfaceContactOptions::approach) ----

// Both solves are exact active-set solutions of the same linearised problems, converged in the
// geometry to geometry_tolerance = 1e-10 (normals, gaps relative to δ): F comes back to 1e-8 F.
// Deeper, 1.5 δ: F(1.5 δ)/F(δ) = 1.5^{3/2} (Hertz) to 5 % (measured +1.3 %), and F(δ) itself
// within 15 % of two-body Hertz (4/3) E* √R δ^{3/2} (measured +10.2 %, +9.4 % at 5 elements
// across a: the hemisphere clamped at its flat face is stiffer than Hertz's half-space; see
// NewtonBall).
TEST(FemPrescribedApproach, LinearCurvedSolveRoundTripAndHertz) {
  const double force = 0.03;
  LinearContactSolver solver(fingertip(force, ball_radius(), 3.0), kMaterial);
  SurfaceContactOptions by_force;
  by_force.normal_force = force;
  by_force.friction_coefficient = 0.5;
  const PlaneContactResult f = solver.solve(ball_below(), by_force);
  SurfaceContactOptions by_approach = by_force;
  by_approach.approach = f.approach;
  by_approach.normal_force = -1.0;  // unused when the approach is given
  const PlaneContactResult a = solver.solve(ball_below(), by_approach);
  print("linear ball by force", f);
  print("linear ball by approach", a);
  expect_round_trip(f, a, force, kUp, 1e-8, 0.5);
  for (int node : a.patch.nodes) EXPECT_LE(std::abs(a.gap(node)), 1e-9 * a.approach) << node;

  by_approach.approach = 1.5 * f.approach;
  const PlaneContactResult deeper = solver.solve(ball_below(), by_approach);
  ASSERT_EQ(deeper.status, SolveStatus::kConverged);
  const double ratio = force_along(deeper, kUp) / force;
  std::printf(
      "F(1.5 delta)/F(delta) = %.4f (Hertz %.4f); F(delta)/Hertz = %.4f\n", ratio,
      std::pow(1.5, 1.5),
      force / (4.0 / 3.0 * e_star() * std::sqrt(ball_radius()) * std::pow(f.approach, 1.5)));
  EXPECT_NEAR(ratio, std::pow(1.5, 1.5), 0.05 * std::pow(1.5, 1.5));
  EXPECT_GT(deeper.patch.nodes.size(), f.patch.nodes.size());
  EXPECT_NEAR(force / (4.0 / 3.0 * e_star() * std::sqrt(ball_radius()) * std::pow(f.approach, 1.5)),
              1.0, 0.15);

  // rejections: non-finite; short of the first touch (the ball touches the pole at δ = 0); a
  // direction along which the ball never reaches the finger
  by_approach.approach = std::numeric_limits<double>::quiet_NaN();
  expect_invalid([&] { solver.solve(ball_below(), by_approach); },
                 {"SurfaceContactOptions.approach", "finite", "nan"});
  by_approach.approach = -1e-6;
  expect_invalid([&] { solver.solve(ball_below(), by_approach); },
                 {"SurfaceContactOptions.approach", "-1e-06", "does not reach the finger", "sphere",
                  "first touch"});
  by_approach.approach = 1e-4;
  by_approach.approach_direction = -kUp;
  expect_invalid([&] { solver.solve(ball_below(), by_approach); },
                 {"SurfaceContactOptions.approach", "does not reach", "more than inf"});
}

// ---- the Newton solver on a plane ----

// Linear material, active set. Round trip: the Newton solves converge to 1e-9 F in the force
// residual (per DoF); F = Σλ over ~40 contact nodes and dF/dδ = 1.5 F/δ put the round trip at
// ~1e-8 F: 1e-7. The condensed solve at that approach solves the same discrete equations
// exactly: 1e-7 F again. Three load steps end at the same δ on a path-independent (linear)
// problem: 1e-7 F.
TEST(FemPrescribedApproach, NewtonLinearPlane) {
  const double force = 0.05;
  const TetMesh mesh = fingertip(force, kR1, 2.0);
  NewtonContactSolver newton(mesh, kMaterial);
  NewtonContactOptions no;
  no.normal_force = force;
  no.material_model = MaterialModel::kLinear;
  const PlaneContactResult f = newton.solve(plane_below_pole(), no);
  NewtonContactOptions ao = no;
  ao.approach = f.approach;
  ao.normal_force = -1.0;  // unused
  const PlaneContactResult a = newton.solve(plane_below_pole(), ao);
  print("Newton linear plane by force", f);
  print("Newton linear plane by approach", a);
  expect_round_trip(f, a, force, kUp, 1e-7, 1.0);

  LinearContactSolver linear(mesh, kMaterial);
  PlaneContactOptions lo;
  lo.approach = f.approach;
  const PlaneContactResult ref = linear.solve(plane_below_pole(), lo);
  ASSERT_EQ(ref.status, SolveStatus::kConverged);
  EXPECT_EQ(a.patch.nodes, ref.patch.nodes);
  EXPECT_NEAR(a.patch.normal_force, ref.patch.normal_force, 1e-7 * force);
  EXPECT_LT((a.traction - ref.traction).lpNorm<Eigen::Infinity>(), 1e-7 * force);

  ao.load_steps = 3;
  const PlaneContactResult stepped = newton.solve(plane_below_pole(), ao);
  ASSERT_EQ(stepped.status, SolveStatus::kConverged);
  EXPECT_NEAR(stepped.patch.normal_force, a.patch.normal_force, 1e-7 * force);

  // deeper gives more force, F ∝ δ^{3/2} to 5 % (as the condensed plane test)
  ao.load_steps = 1;
  ao.approach = 1.5 * f.approach;
  const PlaneContactResult deeper = newton.solve(plane_below_pole(), ao);
  ASSERT_EQ(deeper.status, SolveStatus::kConverged);
  EXPECT_NEAR(deeper.patch.normal_force / force, std::pow(1.5, 1.5), 0.05 * std::pow(1.5, 1.5));
}

// Neo-Hookean (from the linear solve at the first step's approach). Round trip to 1e-7 F (as
// the linear one). The load steps and the warm start from the solution at 0.6 δ reach the same
// equilibrium (a hyperelastic solution at given δ does not depend on the path): 1e-7 F.
TEST(FemPrescribedApproach, NewtonNeoHookeanPlane) {
  const double force = 0.1;
  NewtonContactSolver newton(fingertip(force, kR1, 2.5), kMaterial);
  NewtonContactOptions no;
  no.normal_force = force;
  no.friction_coefficient = 0.5;
  const PlaneContactResult f = newton.solve(plane_below_pole(), no);
  NewtonContactOptions ao = no;
  ao.approach = f.approach;
  const PlaneContactResult a = newton.solve(plane_below_pole(), ao);
  print("Newton neo-Hookean plane by force", f);
  print("Newton neo-Hookean plane by approach", a);
  expect_round_trip(f, a, force, kUp, 1e-7, 0.5);

  ao.load_steps = 2;
  const PlaneContactResult stepped = newton.solve(plane_below_pole(), ao);
  print("Newton neo-Hookean plane, 2 approach steps", stepped);
  ASSERT_EQ(stepped.status, SolveStatus::kConverged);
  EXPECT_EQ(stepped.patch.nodes, a.patch.nodes);
  EXPECT_NEAR(stepped.patch.normal_force, a.patch.normal_force, 1e-7 * force);

  ao.load_steps = 1;
  ao.approach = 0.6 * f.approach;
  const PlaneContactResult part = newton.solve(plane_below_pole(), ao);
  ASSERT_EQ(part.status, SolveStatus::kConverged);
  EXPECT_LT(part.patch.normal_force, force);
  ao.approach = f.approach;
  ao.warm_start = &part;
  const PlaneContactResult warm = newton.solve(plane_below_pole(), ao);
  print("Newton neo-Hookean plane, warm start", warm);
  ASSERT_EQ(warm.status, SolveStatus::kConverged);
  EXPECT_EQ(warm.patch.nodes, a.patch.nodes);
  EXPECT_NEAR(warm.patch.normal_force, a.patch.normal_force, 1e-7 * force);
}

// The locking-free ANP element (kAuto at ν = 0.49), linear material: started from the linear-tet
// guess at the approach (anp_equivalent), then Newton on the ANP tangent. Round trip to 1e-7 F
// (the Newton tolerance, as above).
TEST(FemPrescribedApproach, AnpPlane) {
  const double force = 0.05;
  const ElasticMaterial rubber{1.0e6, 0.49};
  NewtonContactSolver newton(fingertip(force, kR1, 2.0), rubber);
  NewtonContactOptions no;
  no.normal_force = force;
  no.material_model = MaterialModel::kLinear;
  const PlaneContactResult f = newton.solve(plane_below_pole(), no);
  EXPECT_EQ(f.element, ElementKind::kAveragedNodalPressure);
  NewtonContactOptions ao = no;
  ao.approach = f.approach;
  const PlaneContactResult a = newton.solve(plane_below_pole(), ao);
  print("ANP plane by force", f);
  print("ANP plane by approach", a);
  expect_round_trip(f, a, force, kUp, 1e-7, 1.0);
  EXPECT_EQ(a.element, ElementKind::kAveragedNodalPressure);
}

// The smoothed eq. (7) at a prescribed approach: ε = (smoothing δ)² with δ fixed, while the
// force solve froze ε at an iterate's |δ| within 1e-3 of the final one; the smoothing moves the
// solution by < 1e-5 (newton_contact.hpp), so the two ε's differ in effect by ~1e-8 F: 1e-6.
TEST(FemPrescribedApproach, SmoothedPlane) {
  const double force = 0.05;
  NewtonContactSolver newton(fingertip(force, kR1, 2.0), kMaterial);
  NewtonContactOptions no;
  no.normal_force = force;
  no.material_model = MaterialModel::kLinear;
  no.method = ContactMethod::kSmoothed;
  const PlaneContactResult f = newton.solve(plane_below_pole(), no);
  NewtonContactOptions ao = no;
  ao.approach = f.approach;
  const PlaneContactResult a = newton.solve(plane_below_pole(), ao);
  print("smoothed plane by force", f);
  print("smoothed plane by approach", a);
  expect_round_trip(f, a, force, kUp, 1e-6, 1.0, true);
}

// ---- the Newton solver against a ball and an oblique plane ----

// Active set, linear and neo-Hookean. Round trips to 1e-7 F (the Newton tolerance 1e-9 F, as on
// the plane); the linear Newton solve at the approach equals the condensed curved solve there
// (the same discrete problem: 1e-7 F); deeper: F ∝ δ^{3/2} to 5 % (measured +1.6 %). Against
// two-body Hertz (4/3) E* √R δ^{3/2}, 1/R = 1/R1 + 1/R2: the hemisphere clamped at its flat face
// is stiffer than Hertz's half-space (the plane solves too: δ 7 % below Hertz at a/R1 ≈ 0.05),
// measured F +9.9 % (linear), +9.4 % (neo-Hookean), and still +9.4 % at 5 elements across a
// (the condensed solve): 15 %. The ball-to-plane force ratio at one δ cancels most of it
// and checks the two-body radius: √(R/R1) to 3 % (measured −1.7 %).
TEST(FemPrescribedApproach, NewtonBall) {
  const double force = 0.03;
  const TetMesh mesh = fingertip(force, ball_radius(), 2.5);
  NewtonContactSolver newton(mesh, kMaterial);
  for (const MaterialModel model : {MaterialModel::kLinear, MaterialModel::kNeoHookean}) {
    SCOPED_TRACE(to_string(model));
    NewtonContactOptions no;
    no.normal_force = force;
    no.friction_coefficient = 0.5;
    no.material_model = model;
    const PlaneContactResult f = newton.solve(ball_below(), kUp, no);
    NewtonContactOptions ao = no;
    ao.approach = f.approach;
    const PlaneContactResult a = newton.solve(ball_below(), kUp, ao);
    print("Newton ball by force", f);
    print("Newton ball by approach", a);
    expect_round_trip(f, a, force, kUp, 1e-7, 0.5);
    if (model == MaterialModel::kLinear) {
      LinearContactSolver linear(mesh, kMaterial);
      SurfaceContactOptions lo;
      lo.approach = f.approach;
      const PlaneContactResult ref = linear.solve(ball_below(), lo);
      ASSERT_EQ(ref.status, SolveStatus::kConverged);
      EXPECT_EQ(a.patch.nodes, ref.patch.nodes);
      EXPECT_NEAR(force_along(a, kUp), force_along(ref, kUp), 1e-7 * force);
      EXPECT_LT((a.traction - ref.traction).lpNorm<Eigen::Infinity>(), 1e-7 * force);
    }
    ao.approach = 1.5 * f.approach;
    const PlaneContactResult deeper = newton.solve(ball_below(), kUp, ao);
    ASSERT_EQ(deeper.status, SolveStatus::kConverged);
    const double hertz =
        4.0 / 3.0 * e_star() * std::sqrt(ball_radius()) * std::pow(f.approach, 1.5);
    std::printf("F(1.5 delta)/F(delta) = %.4f (Hertz %.4f); F(delta)/Hertz = %.4f\n",
                force_along(deeper, kUp) / force, std::pow(1.5, 1.5), force / hertz);
    EXPECT_NEAR(force_along(deeper, kUp) / force, std::pow(1.5, 1.5), 0.05 * std::pow(1.5, 1.5));
    EXPECT_NEAR(force / hertz, 1.0, 0.15);
    // the two-body radius: at one δ the plane (R = R1) and the ball (1/R = 1/R1 + 1/R2) give
    // F_ball / F_plane = √(R/R1) by Hertz; the clamped body's stiffening mostly cancels
    NewtonContactOptions po = no;
    po.approach = f.approach;
    const PlaneContactResult plane = newton.solve(plane_below_pole(), po);
    ASSERT_EQ(plane.status, SolveStatus::kConverged);
    const double two_body = force / plane.patch.normal_force / std::sqrt(ball_radius() / kR1);
    std::printf("(F_ball / F_plane) / sqrt(R / R1) = %.4f\n", two_body);
    EXPECT_NEAR(two_body, 1.0, 0.03);
  }
}

// Smoothed eq. (7) against the ball (neo-Hookean, two approach steps) and the oblique plane
// (RigidSurface::plane moved along d at 0.3 rad from its normal: δ along d, F = Σλ (m·d)).
// Tolerances: smoothed 1e-6 (the ε argument of SmoothedPlane); the oblique active set 1e-7.
TEST(FemPrescribedApproach, SmoothedBallAndObliquePlane) {
  const double force = 0.03;
  NewtonContactSolver newton(fingertip(force, ball_radius(), 2.0), kMaterial);
  NewtonContactOptions no;
  no.normal_force = force;
  no.method = ContactMethod::kSmoothed;
  const PlaneContactResult f = newton.solve(ball_below(), kUp, no);
  NewtonContactOptions ao = no;
  ao.approach = f.approach;
  ao.load_steps = 2;
  const PlaneContactResult a = newton.solve(ball_below(), kUp, ao);
  print("smoothed neo-Hookean ball by force", f);
  print("smoothed neo-Hookean ball by approach", a);
  expect_round_trip(f, a, force, kUp, 1e-6, 1.0, true);

  const RigidSurface plane = RigidSurface::plane(plane_below_pole());
  const Vec3 d(std::sin(0.3), 0.0, std::cos(0.3));
  NewtonContactOptions po;
  po.normal_force = force;
  po.material_model = MaterialModel::kLinear;
  const PlaneContactResult pf = newton.solve(plane, d, po);
  po.approach = pf.approach;
  const PlaneContactResult pa = newton.solve(plane, d, po);
  ASSERT_EQ(pa.status, SolveStatus::kConverged);
  expect_round_trip(pf, pa, force, d, 1e-7, 1.0);
  EXPECT_NEAR(pa.patch.torsional_friction, pa.patch.max_torque / force,
              1e-6 * pa.patch.torsional_friction);
}

// ---- rejections ----

TEST(FemPrescribedApproach, NewtonRejections) {
  const double force = 0.03;
  NewtonContactSolver newton(fingertip(force, ball_radius(), 2.0), kMaterial);
  NewtonContactOptions ao;
  ao.material_model = MaterialModel::kLinear;
  ao.approach = std::numeric_limits<double>::infinity();
  expect_invalid([&] { newton.solve(plane_below_pole(), ao); },
                 {"NewtonContactOptions.approach", "finite", "inf"});
  expect_invalid([&] { newton.solve(ball_below(), kUp, ao); },
                 {"NewtonContactOptions.approach", "finite", "inf"});
  ao.approach = -1e-6;  // the plane and the ball touch the pole at δ = 0
  expect_invalid([&] { newton.solve(plane_below_pole(), ao); },
                 {"NewtonContactOptions.approach", "-1e-06", "does not reach the finger", "plane",
                  "more than 0 m"});
  expect_invalid(
      [&] { newton.solve(ball_below(), kUp, ao); },
      {"NewtonContactOptions.approach", "-1e-06", "does not reach the finger", "sphere"});
  ao.method = ContactMethod::kSmoothed;
  expect_invalid([&] { newton.solve(ball_below(), kUp, ao); },
                 {"NewtonContactOptions.approach", "does not reach the finger"});
  // the friction-coupled solves iterate at a prescribed force: refused, not ignored
  ao.method = ContactMethod::kActiveSet;
  ao.approach = 1e-5;
  expect_invalid(
      [&] { solve_friction_coupled(newton, plane_below_pole(), ao, SlidingFriction{}); },
      {"NewtonContactOptions.approach", "friction-coupled", "prescribed force", "1e-05"});
  expect_invalid([&] { solve_friction_coupled(newton, ball_below(), kUp, ao, SlidingFriction{}); },
                 {"NewtonContactOptions.approach", "friction-coupled", "prescribed force"});
  // normal_force is not checked when the approach is given
  ao.normal_force = -1.0;
  const PlaneContactResult r = newton.solve(plane_below_pole(), ao);
  EXPECT_EQ(r.status, SolveStatus::kConverged);
  EXPECT_GT(r.patch.normal_force, 0.0);
}

}  // namespace
}  // namespace softgrasp::fem
