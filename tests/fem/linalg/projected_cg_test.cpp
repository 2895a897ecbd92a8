// The projected conjugate gradients of the large-set plane solve (src/softgrasp/fem/
// projected_cg.hpp): against a dense solve of the same saddle system, and the plane solve's CG
// route against its direct route on the same mesh.
#include "softgrasp/fem/linalg/projected_cg.hpp"  // private (src/)

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <memory>
#include <random>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

// A random SPD "flexibility" over m candidates, with a spread of scales like a graded mesh's.
Eigen::MatrixXd random_spd(Eigen::Index m, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd A(m, m);
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < m; ++j) A(i, j) = u(gen);
  Eigen::MatrixXd G = A * A.transpose() / static_cast<double>(m);
  G.diagonal().array() += 0.05;
  return 1e-4 * G;  // m/N
}

internal::ProjectedCgProblem dense_problem(const Eigen::MatrixXd& G, std::vector<int> set) {
  internal::ProjectedCgProblem pb;
  pb.set = std::move(set);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0.0, 1e-4);
  pb.b.resize(G.rows());
  for (Eigen::Index i = 0; i < G.rows(); ++i) pb.b(i) = u(gen);
  pb.preconditioner = G.diagonal().cwiseInverse();
  pb.floor = 1.0;  // |δ| < 1 m here: the tolerances below act as absolute (m)
  pb.product = [&G](const std::vector<int>& s, const Eigen::VectorXd& p) {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(G.rows());
    for (std::size_t a = 0; a < s.size(); ++a) out += G.col(s[a]) * p(static_cast<Eigen::Index>(a));
    return out;
  };
  return pb;
}

TEST(FemProjectedCg, ForceGivenMatchesTheDenseSaddleSolve) {
  const Eigen::MatrixXd G = random_spd(40, 1);
  internal::ProjectedCgProblem pb = dense_problem(G, {1, 3, 4, 8, 9, 10, 15, 20, 21, 30, 33, 39});
  pb.force = 2.0;
  pb.tolerance = 1e-13;  // m; the gaps are ~1e-4 m: 9 digits (round-off of the products ~1e-14)
  const auto na = static_cast<Eigen::Index>(pb.set.size());
  // [G_AA −1; 1ᵀ 0][x; δ] = [−b_A; F] by LU
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(na + 1, na + 1);
  Eigen::VectorXd rhs(na + 1);
  for (Eigen::Index a = 0; a < na; ++a) {
    for (Eigen::Index c = 0; c < na; ++c) M(a, c) = G(pb.set[a], pb.set[c]);
    M(a, na) = -1.0;
    M(na, a) = 1.0;
    rhs(a) = -pb.b(pb.set[a]);
  }
  rhs(na) = *pb.force;
  const Eigen::VectorXd exact = M.partialPivLu().solve(rhs);
  const internal::ProjectedCgResult r = internal::projected_cg(pb, Eigen::VectorXd::Zero(na));
  ASSERT_TRUE(r.converged) << r.gap_residual << " after " << r.products;
  // CG in exact arithmetic ends within na + 1 products; round-off allows a few more
  EXPECT_LE(r.products, na + 10);
  EXPECT_NEAR(r.x.sum(), *pb.force, 1e-12 * *pb.force);  // every iterate keeps Σx = F
  EXPECT_LT((r.x - exact.head(na)).lpNorm<Eigen::Infinity>(), 1e-8 * exact.head(na).norm());
  EXPECT_NEAR(r.delta, exact(na), 1e-9 * std::abs(exact(na)));
  // Gx over every candidate, also off the set
  Eigen::VectorXd x_all = Eigen::VectorXd::Zero(G.rows());
  for (Eigen::Index a = 0; a < na; ++a) x_all(pb.set[a]) = r.x(a);
  EXPECT_LT((r.Gx - G * x_all).lpNorm<Eigen::Infinity>(), 1e-12 * (G * x_all).norm());
}

TEST(FemProjectedCg, ApproachGivenMatchesTheDenseSolve) {
  const Eigen::MatrixXd G = random_spd(30, 2);
  internal::ProjectedCgProblem pb = dense_problem(G, {0, 2, 5, 7, 11, 12, 13, 29});
  pb.approach = 3e-4;
  pb.tolerance = 1e-15;
  const auto na = static_cast<Eigen::Index>(pb.set.size());
  Eigen::MatrixXd GAA(na, na);
  Eigen::VectorXd rhs(na);
  for (Eigen::Index a = 0; a < na; ++a) {
    for (Eigen::Index c = 0; c < na; ++c) GAA(a, c) = G(pb.set[a], pb.set[c]);
    rhs(a) = pb.approach - pb.b(pb.set[a]);
  }
  const Eigen::VectorXd exact = GAA.llt().solve(rhs);
  const internal::ProjectedCgResult r = internal::projected_cg(pb, Eigen::VectorXd::Ones(na));
  ASSERT_TRUE(r.converged);
  EXPECT_LT((r.x - exact).lpNorm<Eigen::Infinity>(), 1e-8 * exact.norm());
  EXPECT_EQ(r.delta, pb.approach);
  EXPECT_LE(r.gap_residual, pb.tolerance);
}

TEST(FemProjectedCg, StopsAtItsProductBudgetWithTheResidual) {
  const Eigen::MatrixXd G = random_spd(40, 3);
  std::vector<int> all(40);
  for (int i = 0; i < 40; ++i) all[static_cast<std::size_t>(i)] = i;
  internal::ProjectedCgProblem pb = dense_problem(G, all);
  pb.force = 1.0;
  pb.tolerance = 1e-15;
  pb.max_products = 3;
  const internal::ProjectedCgResult r = internal::projected_cg(pb, Eigen::VectorXd::Zero(40));
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.products, 3);
  EXPECT_GT(r.gap_residual, pb.tolerance);
}

// Products with round-off that differs between calls (as full solves of an ill-conditioned K
// have): CG stalls at a floor instead of reaching an unreachable target, keeps its best iterate
// and counts as converged only below stall_tolerance.
TEST(FemProjectedCg, StallsAtTheProductsNoiseFloor) {
  const Eigen::MatrixXd G = random_spd(60, 4);
  std::vector<int> all(60);
  for (int i = 0; i < 60; ++i) all[static_cast<std::size_t>(i)] = i;
  internal::ProjectedCgProblem pb = dense_problem(G, all);
  auto exact = pb.product;
  auto gen = std::make_shared<std::mt19937>(11);
  pb.product = [exact, gen](const std::vector<int>& s, const Eigen::VectorXd& p) {
    Eigen::VectorXd out = exact(s, p);
    std::uniform_real_distribution<double> u(-1e-7, 1e-7);  // relative noise per entry
    for (Eigen::Index i = 0; i < out.size(); ++i) out(i) *= 1.0 + u(*gen);
    return out;
  };
  pb.force = 1.0;
  pb.tolerance = 1e-16;  // far below what 1e-7 noise on gaps ~1e-4 m allows
  pb.stall_tolerance = 0.0;
  const internal::ProjectedCgResult strict = internal::projected_cg(pb, Eigen::VectorXd::Zero(60));
  EXPECT_FALSE(strict.converged);
  EXPECT_LT(strict.products, pb.max_products);  // stopped by the stall, not the budget
  EXPECT_NEAR(strict.x.sum(), 1.0, 1e-9);       // the best iterate still carries the force
  // the floor: a few times the noise on the gaps (1e-7 × |Gx| ≈ 1e-11 m), far above 1e-16
  EXPECT_LT(strict.gap_residual, 1e-9);
  pb.stall_tolerance = 10.0 * strict.gap_residual;
  gen->seed(11);
  const internal::ProjectedCgResult lenient = internal::projected_cg(pb, Eigen::VectorXd::Zero(60));
  EXPECT_TRUE(lenient.converged);
}

// The plane solve with CG from the first iteration (direct_set_limit = 0) against the direct
// route on the same mesh: the same active set and, to the CG tolerance (1e-8 δ on the gaps;
// measured 1e-9 on δ and < 1e-8 F on λ), the same tractions and approach.
TEST(FemProjectedCg, PlaneSolveByCgMatchesTheDirectRoute) {
  const double R = 0.01, F = 0.05;
  const ElasticMaterial material{1e6, 0.3};
  SphereFingertipOptions o;
  o.radius = R;
  o.contact_radius = hertz_sphere_on_plane(R, 1e6, 0.3, F).contact_radius;
  o.elements_across_contact = 3.0;
  LinearContactSolver solver(make_sphere_fingertip(o), material);
  RigidPlane plane;
  plane.point = Vec3(0, 0, -R);
  PlaneContactOptions direct;
  direct.normal_force = F;
  const PlaneContactResult a = solver.solve(plane, direct);
  ASSERT_EQ(a.status, SolveStatus::kConverged);
  ASSERT_GT(a.patch.nodes.size(), 30u);
  PlaneContactOptions by_cg = direct;
  by_cg.direct_set_limit = 0;
  const PlaneContactResult b = solver.solve(plane, by_cg);
  ASSERT_EQ(b.status, SolveStatus::kConverged) << to_string(b.status) << " " << b.residual;
  EXPECT_EQ(b.patch.nodes, a.patch.nodes);
  EXPECT_NEAR(b.approach, a.approach, 1e-9 * a.approach);
  EXPECT_LT((b.traction - a.traction).lpNorm<Eigen::Infinity>(), 1e-8 * F);
  EXPECT_NEAR(b.traction.sum(), F, 1e-12 * F);
  // the final full solve's gaps: each CG product carries the factorization's round-off, so CG
  // stops at 1e-8 δ on A (or accepts its stall floor up to 1e-6 δ, projected_cg.hpp); measured
  // 7e-9 here
  EXPECT_LT(b.residual, 1e-7);
  EXPECT_NEAR(b.patch.area, a.patch.area, 1e-8 * a.patch.area);
  // switching from the direct route to CG part-way (sets of > 20 nodes by CG)
  PlaneContactOptions mixed = direct;
  mixed.direct_set_limit = 20;
  const PlaneContactResult m = solver.solve(plane, mixed);
  ASSERT_EQ(m.status, SolveStatus::kConverged);
  EXPECT_EQ(m.patch.nodes, a.patch.nodes);
  EXPECT_LT((m.traction - a.traction).lpNorm<Eigen::Infinity>(), 1e-8 * F);
  // the prescribed approach through CG gives the force back
  PlaneContactOptions at_approach;
  at_approach.approach = a.approach;
  at_approach.direct_set_limit = 0;
  const PlaneContactResult c = solver.solve(plane, at_approach);
  ASSERT_EQ(c.status, SolveStatus::kConverged);
  EXPECT_EQ(c.patch.nodes, a.patch.nodes);
  EXPECT_NEAR(c.patch.normal_force, F, 1e-8 * F);
  std::printf("%ld nodes, %zu contact nodes; direct: %d iterations, %d solves; CG: %d "
              "iterations, %d solves\n",
              static_cast<long>(solver.mesh().num_nodes()), b.patch.nodes.size(), a.iterations,
              a.linear_solves, b.iterations, b.linear_solves);
}

// A flat block pressed by a plane over its whole top face: the first active set (every top node,
// all at the same distance) is already above the limit, so CG runs before any δ is known (its
// tolerances are relative to the running δ). Same contact as the direct route, by force and by
// approach.
TEST(FemProjectedCg, FlatFaceStartsInCg) {
  const double L = 0.01, H = 0.004, F = 2.0;
  const TetMesh block = testing::kuhn_grid(
      testing::evenly_spaced(0.0, L, 6), testing::evenly_spaced(0.0, L, 6),
      testing::evenly_spaced(0.0, H, 3), [](int, int, int k) { return k == 0; });
  LinearContactSolver solver(block, ElasticMaterial{1e6, 0.3});
  RigidPlane top;  // above the block, pressing down: outward normal toward the finger, −z
  top.point = Vec3(0, 0, H);
  top.normal = -Vec3::UnitZ();
  PlaneContactOptions direct;
  direct.normal_force = F;
  const PlaneContactResult a = solver.solve(top, direct);
  ASSERT_EQ(a.status, SolveStatus::kConverged);
  ASSERT_EQ(a.patch.nodes.size(), 49u);  // the whole 7 × 7 top face
  PlaneContactOptions by_cg = direct;
  by_cg.direct_set_limit = 20;  // < 49: CG from the first iteration
  const PlaneContactResult b = solver.solve(top, by_cg);
  ASSERT_EQ(b.status, SolveStatus::kConverged) << to_string(b.status) << " " << b.residual;
  EXPECT_EQ(b.patch.nodes, a.patch.nodes);
  EXPECT_NEAR(b.approach, a.approach, 1e-7 * a.approach);  // CG stops at 1e-8 δ on the gaps
  EXPECT_LT((b.traction - a.traction).lpNorm<Eigen::Infinity>(), 1e-6 * F);
  PlaneContactOptions at_approach;
  at_approach.approach = a.approach;
  at_approach.direct_set_limit = 0;
  const PlaneContactResult c = solver.solve(top, at_approach);
  ASSERT_EQ(c.status, SolveStatus::kConverged);
  EXPECT_EQ(c.patch.nodes, a.patch.nodes);
  EXPECT_NEAR(c.patch.normal_force, F, 1e-6 * F);
}

}  // namespace
}  // namespace softgrasp::fem
