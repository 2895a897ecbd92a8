// NewtonContactOptions' dead nodal loads and warm start (the hooks the friction-coupled and
// swept Newton solves build on).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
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

TetMesh coarse_mesh(double force) {
  SphereFingertipOptions o;
  o.radius = kRadius;
  o.contact_radius =
      hertz_sphere_on_plane(kRadius, kMaterial.youngs_modulus, kMaterial.poissons_ratio, force)
          .contact_radius;
  o.elements_across_contact = 3.0;
  o.growth = 0.6;
  return make_sphere_fingertip(o);
}

double max_traction_difference(const PlaneContactResult& a, const PlaneContactResult& b) {
  return (a.traction - b.traction).lpNorm<Eigen::Infinity>();
}

// A warm start from the solution at 0.9 F (the previous point of a sweep) reaches the same solution at F as a solve from rest:
// the same contact set, λ and δ to the Newton tolerance (1e-9 of F; 1e-7 leaves room for the
// two paths' different round-off and last iterates), in fewer iterations.
TEST(FemNewtonHooks, WarmStartReachesTheSolutionFromRest) {
  const double force = 0.05;
  NewtonContactSolver solver(coarse_mesh(force), kMaterial);
  NewtonContactOptions o;
  o.normal_force = force;
  const PlaneContactResult from_rest = solver.solve(plane_below_pole(), o);
  ASSERT_EQ(from_rest.status, SolveStatus::kConverged);
  NewtonContactOptions half = o;
  half.normal_force = 0.9 * force;
  const PlaneContactResult start = solver.solve(plane_below_pole(), half);
  ASSERT_EQ(start.status, SolveStatus::kConverged);
  NewtonContactOptions warm = o;
  warm.warm_start = &start;
  const PlaneContactResult warmed = solver.solve(plane_below_pole(), warm);
  ASSERT_EQ(warmed.status, SolveStatus::kConverged);
  EXPECT_EQ(warmed.patch.nodes, from_rest.patch.nodes);
  EXPECT_LT(max_traction_difference(warmed, from_rest), 1e-7 * force);
  EXPECT_NEAR(warmed.approach, from_rest.approach, 1e-7 * from_rest.approach);
  std::printf("from rest: %d iterations, %d factorizations; warm: %d, %d\n", from_rest.iterations,
              from_rest.linear_solves, warmed.iterations, warmed.linear_solves);
  EXPECT_LE(warmed.linear_solves, from_rest.linear_solves);
  // warm start at the same force: already converged, no factorization needed beyond a check
  NewtonContactOptions same = o;
  same.warm_start = &from_rest;
  const PlaneContactResult again = solver.solve(plane_below_pole(), same);
  ASSERT_EQ(again.status, SolveStatus::kConverged);
  EXPECT_LT(max_traction_difference(again, from_rest), 1e-9 * force);
  EXPECT_LE(again.linear_solves, 1);
}

// A dead tangential load on the contact nodes: for the linear material the free rows of K u
// must equal λ m + f_ext exactly (eq. 9 with the load), checked through the assembled K — an
// independent evaluation of the equilibrium the solver claims; the total reaction at the fixed
// nodes then balances Σλ m + Σ f_ext (Newton's third law through the body).
TEST(FemNewtonHooks, DeadLoadEntersTheEquilibrium) {
  const double force = 0.05;
  const TetMesh mesh = coarse_mesh(force);
  NewtonContactSolver solver(mesh, kMaterial);
  NewtonContactOptions o;
  o.normal_force = force;
  o.material_model = MaterialModel::kLinear;
  o.element = ElementKind::kLinearTet;
  const PlaneContactResult plain = solver.solve(plane_below_pole(), o);
  ASSERT_EQ(plain.status, SolveStatus::kConverged);
  // a load of 0.2 λ_i along x on every contact node (friction-like: μ = 0.2, v̂ = −x)
  PointMatrix load = PointMatrix::Zero(mesh.num_nodes(), 3);
  for (int i : plain.patch.nodes) load(i, 0) = 0.2 * plain.traction(i);
  o.external_load = load;
  const PlaneContactResult loaded = solver.solve(plane_below_pole(), o);
  ASSERT_EQ(loaded.status, SolveStatus::kConverged);
  const Eigen::SparseMatrix<double> K = assemble_stiffness(mesh, kMaterial);
  Eigen::VectorXd u(3 * mesh.num_nodes());
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i)
    u.segment<3>(3 * i) = loaded.displacement.row(i).transpose();
  const Eigen::VectorXd Ku = K * u;
  double worst = 0.0;
  Vec3 reaction = Vec3::Zero();
  Vec3 applied = Vec3::Zero();
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    const Vec3 f = loaded.traction(i) * Vec3::UnitZ() + load.row(i).transpose();
    if (mesh.is_fixed(static_cast<int>(i))) {
      reaction += Ku.segment<3>(3 * i);
    } else {
      worst = std::max(worst, (Ku.segment<3>(3 * i) - f).lpNorm<Eigen::Infinity>());
      applied += f;
    }
  }
  EXPECT_LT(worst, 1e-8 * force);  // Newton tolerance 1e-9 F, linear: one exact step per set
  EXPECT_LT((reaction + applied).norm(), 1e-8 * force);
  EXPECT_NEAR(applied.x(), 0.2 * force, 1e-9 * force);
  // the load changes the solution (it shifts the patch; its direction is not asserted)
  EXPECT_GT(std::abs(loaded.patch.pressure_center.x() - plain.patch.pressure_center.x()),
            1e-3 * plain.patch.contact_radius);
  // a zero load is no load, bit for bit
  o.external_load = PointMatrix::Zero(mesh.num_nodes(), 3);
  const PlaneContactResult zero = solver.solve(plane_below_pole(), o);
  EXPECT_EQ(zero.approach, plain.approach);
  EXPECT_EQ(zero.traction, plain.traction);
}

TEST(FemNewtonHooks, RejectsMismatchedLoadsAndWarmStarts) {
  const double force = 0.05;
  const TetMesh mesh = coarse_mesh(force);
  NewtonContactSolver solver(mesh, kMaterial);
  NewtonContactOptions o;
  o.normal_force = force;
  o.external_load = PointMatrix::Zero(3, 3);
  try {
    solver.solve(plane_below_pole(), o);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("NewtonContactOptions.external_load"), std::string::npos)
        << e.what();
  }
  o.external_load = PointMatrix::Zero(mesh.num_nodes(), 3);
  o.external_load(0, 0) = std::nan("");
  EXPECT_THROW(solver.solve(plane_below_pole(), o), InvalidInput);
  o.external_load.resize(0, 3);
  PlaneContactResult bogus;  // not converged, no rows
  o.warm_start = &bogus;
  try {
    solver.solve(plane_below_pole(), o);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("NewtonContactOptions.warm_start"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace softgrasp::fem
