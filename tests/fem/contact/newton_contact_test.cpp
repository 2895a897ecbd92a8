#include "softgrasp/fem/contact/newton_contact.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

constexpr double kRadius = 0.01;
const ElasticMaterial kMaterial{1.0e6, 0.3};

RigidPlane plane_below_pole() {
  RigidPlane p;
  p.point = Vec3(0, 0, -kRadius);
  p.normal = Vec3::UnitZ();
  return p;
}

// A coarse hemisphere graded for `force` (fast tests).
TetMesh coarse_mesh(double force, double across = 3.0) {
  SphereFingertipOptions o;
  o.radius = kRadius;
  o.contact_radius =
      hertz_sphere_on_plane(kRadius, kMaterial.youngs_modulus, kMaterial.poissons_ratio, force)
          .contact_radius;
  o.elements_across_contact = across;
  o.growth = 0.6;
  return make_sphere_fingertip(o);
}

void print(const char* what, const PlaneContactResult& r) {
  std::printf(
      "%s: %s, %d iterations, %d factorizations, residual %.1e, delta %.5f mm, "
      "a %.4f mm, %zu contact nodes, tau_max %.4e N m, %.2f s\n",
      what, to_string(r.status), r.iterations, r.linear_solves, r.residual, 1e3 * r.approach,
      1e3 * r.patch.contact_radius, r.patch.nodes.size(), r.patch.max_torque, r.solve_seconds);
}

TEST(FemNewtonContact, LinearActiveSetReproducesTheCondensedSolver) {
  const double force = 0.05;
  const TetMesh mesh = coarse_mesh(force);
  LinearContactSolver linear(mesh, kMaterial);
  PlaneContactOptions lo;
  lo.normal_force = force;
  const PlaneContactResult a = linear.solve(plane_below_pole(), lo);
  NewtonContactSolver newton(mesh, kMaterial);
  NewtonContactOptions no;
  no.normal_force = force;
  no.material_model = MaterialModel::kLinear;
  const PlaneContactResult b = newton.solve(plane_below_pole(), no);
  print("linear condensed", a);
  print("linear Newton", b);
  ASSERT_EQ(b.status, SolveStatus::kConverged);
  EXPECT_EQ(a.patch.nodes, b.patch.nodes);
  EXPECT_NEAR(b.approach, a.approach, 1e-7 * a.approach);
  EXPECT_NEAR(b.patch.area, a.patch.area, 1e-6 * a.patch.area);
  EXPECT_NEAR(b.traction.sum(), force, 1e-9 * force);
}

TEST(FemNewtonContact, NeoHookeanAgreesWithLinearAtSmallLoad) {
  const double force = 0.01;  // a/R ≈ 0.04
  const TetMesh mesh = coarse_mesh(force);
  NewtonContactSolver newton(mesh, kMaterial);
  NewtonContactOptions no;
  no.normal_force = force;
  no.material_model = MaterialModel::kLinear;
  const PlaneContactResult lin = newton.solve(plane_below_pole(), no);
  no.material_model = MaterialModel::kNeoHookean;
  const PlaneContactResult nh = newton.solve(plane_below_pole(), no);
  print("linear", lin);
  print("neo-Hookean", nh);
  ASSERT_EQ(lin.status, SolveStatus::kConverged);
  ASSERT_EQ(nh.status, SolveStatus::kConverged);
  EXPECT_LT(nh.residual, 1e-9);
  EXPECT_NEAR(nh.traction.sum(), force, 1e-9 * force);
  EXPECT_NEAR(nh.approach / lin.approach, 1.0, 0.01);
  EXPECT_NEAR(nh.patch.contact_radius / lin.patch.contact_radius, 1.0, 0.01);
  EXPECT_NEAR(nh.patch.max_torque / lin.patch.max_torque, 1.0, 0.01);
  for (int i : newton.mesh().boundary_nodes()) {
    if (!newton.mesh().is_fixed(i)) {
      EXPECT_GE(nh.gap(i), -1e-9 * nh.approach) << i;
    }
  }
}

TEST(FemNewtonContact, NeoHookeanLargeLoadConverges) {
  // 2 N on R = 10 mm, E = 1 MPa: Hertz a/R ≈ 0.27, far outside small strain
  const double force = 2.0;
  NewtonContactSolver newton(coarse_mesh(force, 2.5), kMaterial);
  NewtonContactOptions no;
  no.normal_force = force;
  no.load_steps = 2;
  const PlaneContactResult nh = newton.solve(plane_below_pole(), no);
  print("neo-Hookean 2 N", nh);
  no.material_model = MaterialModel::kLinear;
  no.load_steps = 1;
  const PlaneContactResult lin = newton.solve(plane_below_pole(), no);
  print("linear 2 N", lin);
  ASSERT_EQ(nh.status, SolveStatus::kConverged);
  EXPECT_LT(nh.residual, 1e-9);
  EXPECT_NEAR(nh.traction.sum(), force, 1e-9 * force);
  EXPECT_LT(nh.iterations, 60);
  ASSERT_EQ(lin.status, SolveStatus::kConverged);
}

TEST(FemNewtonContact, SmoothedAgreesWithActiveSet) {
  const double force = 0.05;
  NewtonContactSolver newton(coarse_mesh(force), kMaterial);
  NewtonContactOptions no;
  no.normal_force = force;
  no.material_model = MaterialModel::kLinear;
  const PlaneContactResult exact = newton.solve(plane_below_pole(), no);
  no.method = ContactMethod::kSmoothed;
  no.smoothing = 1e-5;
  const PlaneContactResult smooth = newton.solve(plane_below_pole(), no);
  no.smoothing = 1e-3;
  const PlaneContactResult rough = newton.solve(plane_below_pole(), no);
  print("smoothed eq. 7, 1e-3", rough);
  print("active set", exact);
  print("smoothed eq. 7", smooth);
  ASSERT_EQ(exact.status, SolveStatus::kConverged);
  ASSERT_EQ(smooth.status, SolveStatus::kConverged);
  EXPECT_NEAR(smooth.traction.sum(), force, 1e-8 * force);
  EXPECT_NEAR(smooth.approach / exact.approach, 1.0, 0.01);
  EXPECT_NEAR(smooth.patch.contact_radius / exact.patch.contact_radius, 1.0, 0.01);
  EXPECT_NEAR(smooth.patch.max_torque / exact.patch.max_torque, 1.0, 0.01);
  // measured: 1e-5 agrees to < 1e-5; 1e-3 (ε = (1e-3 δ)²) puts a little force on nodes just
  // off the patch (a −0.04 %, τ_max −0.11 %): the smoothing error grows with ε and stays below
  // 1 % at 1e-3
  ASSERT_EQ(rough.status, SolveStatus::kConverged);
  EXPECT_LT(rough.patch.max_torque, (1.0 - 2e-4) * exact.patch.max_torque);
  EXPECT_GT(rough.patch.max_torque, 0.99 * exact.patch.max_torque);
  EXPECT_LT(std::abs(smooth.patch.max_torque - exact.patch.max_torque),
            0.1 * std::abs(rough.patch.max_torque - exact.patch.max_torque));
}

TEST(FemNewtonContact, StatusesAndRejections) {
  NewtonContactSolver newton(coarse_mesh(0.05), kMaterial);
  NewtonContactOptions no;
  no.normal_force = 0.05;
  no.max_iterations = 1;
  const PlaneContactResult r = newton.solve(plane_below_pole(), no);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations);
  EXPECT_TRUE(r.patch.nodes.empty());
  no.max_iterations = 60;
  no.normal_force = -1.0;
  testing::expect_invalid([&] { newton.solve(plane_below_pole(), no); },
                          {"NewtonContactOptions.normal_force", "-1"});
  no.normal_force = 1.0;
  no.smoothing = 0.5;
  testing::expect_invalid([&] { newton.solve(plane_below_pole(), no); }, {"smoothing", "0.5"});
  testing::expect_invalid([] { NewtonContactSolver(testing::unit_cube({}), kMaterial); },
                          {"no fixed nodes"});
  // every boundary node fixed: no contact candidate (the smoothed start would read an empty set)
  testing::expect_invalid(
      [] { NewtonContactSolver(testing::unit_cube({0, 1, 2, 3, 4, 5, 6, 7}), kMaterial); },
      {"NewtonContactSolver", "every boundary node", "8 nodes"});
  EXPECT_STREQ(to_string(SolveStatus::kInvertedElement), "inverted_element");
  EXPECT_STREQ(to_string(ContactMethod::kSmoothed), "smoothed");
}

}  // namespace
}  // namespace softgrasp::fem
