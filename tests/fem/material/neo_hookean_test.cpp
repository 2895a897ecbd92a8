#include "softgrasp/fem/material/neo_hookean.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "fem/fem_test_meshes.hpp"

namespace softgrasp::fem {
namespace {

const ElasticMaterial kMaterial{1.0e6, 0.3};

Eigen::Matrix<double, 4, 3> reference_tet() {
  Eigen::Matrix<double, 4, 3> X;
  X << 0.0, 0.0, 0.0, 1.1, 0.1, 0.0, 0.2, 0.9, 0.1, 0.1, 0.2, 1.2;
  return 0.01 * X;
}

Eigen::Matrix<double, 4, 3> random_displacement(double scale, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Eigen::Matrix<double, 4, 3> u;
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 3; ++i) u(a, i) = scale * uni(rng);
  return u;
}

TEST(FemNeoHookean, ForceIsTheEnergyGradientAndTangentItsJacobian) {
  const auto X = reference_tet();
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const auto u = random_displacement(2e-3, seed);  // strains of order 20 %
    const TetResponse r = tet_response(X, u, kMaterial, MaterialModel::kNeoHookean);
    ASSERT_TRUE(r.valid);
    const double h = 1e-8;
    for (int k = 0; k < 12; ++k) {
      Eigen::Matrix<double, 4, 3> up = u;
      Eigen::Matrix<double, 4, 3> um = u;
      up(k / 3, k % 3) += h;
      um(k / 3, k % 3) -= h;
      const TetResponse p = tet_response(X, up, kMaterial, MaterialModel::kNeoHookean);
      const TetResponse q = tet_response(X, um, kMaterial, MaterialModel::kNeoHookean);
      EXPECT_NEAR((p.energy - q.energy) / (2 * h), r.force(k), 1e-6 * r.force.norm()) << k;
      const Eigen::Matrix<double, 12, 1> col = (p.force - q.force) / (2 * h);
      EXPECT_LT((col - r.tangent.col(k)).norm(), 1e-6 * r.tangent.norm()) << k;
    }
    EXPECT_LT((r.tangent - r.tangent.transpose()).norm(), 1e-9 * r.tangent.norm());
  }
}

TEST(FemNeoHookean, ZeroAtRestAndUnderRigidMotions) {
  const auto X = reference_tet();
  const TetResponse rest =
      tet_response(X, Eigen::Matrix<double, 4, 3>::Zero(), kMaterial, MaterialModel::kNeoHookean);
  EXPECT_NEAR(rest.energy, 0.0, 1e-18);
  EXPECT_LT(rest.force.norm(), 1e-12);
  // at rest the tangent is the linear elastic stiffness
  const auto K = tet_stiffness(X, kMaterial);
  EXPECT_LT((rest.tangent - K).norm(), 1e-9 * K.norm());
  // a large rotation plus a translation: no energy, no force (linear elasticity would strain)
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(1.1, Vec3(1, 2, -1).normalized()).toRotationMatrix();
  Eigen::Matrix<double, 4, 3> u;
  for (int a = 0; a < 4; ++a)
    u.row(a) = (Q * X.row(a).transpose() - X.row(a).transpose() + Vec3(0.3, -0.1, 0.2)).transpose();
  const TetResponse moved = tet_response(X, u, kMaterial, MaterialModel::kNeoHookean);
  EXPECT_NEAR(moved.energy, 0.0, 1e-12 * K.norm() * 1e-4);
  EXPECT_LT(moved.force.norm(), 1e-9 * K.norm() * 0.01);
  // inverted: reported, not a number
  Eigen::Matrix<double, 4, 3> flip = Eigen::Matrix<double, 4, 3>::Zero();
  flip(3, 2) = -0.02;  // the apex through the base
  EXPECT_FALSE(tet_response(X, flip, kMaterial, MaterialModel::kNeoHookean).valid);
}

TEST(FemNeoHookean, BodyResponseAssemblesAndMatchesLinearAtRest) {
  const TetMesh mesh = testing::unit_cube();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3 * mesh.num_nodes());
  const BodyResponse nh =
      compute_body_response(mesh, kMaterial, MaterialModel::kNeoHookean, zero, true);
  const Eigen::SparseMatrix<double> K = assemble_stiffness(mesh, kMaterial);
  EXPECT_LT((Eigen::MatrixXd(nh.tangent) - Eigen::MatrixXd(K)).norm(),
            1e-9 * Eigen::MatrixXd(K).norm());
  EXPECT_LT(nh.force.norm(), 1e-9);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(3 * mesh.num_nodes());
  u(3 * 7 + 2) = 0.05;
  const BodyResponse lin = compute_body_response(mesh, kMaterial, MaterialModel::kLinear, u, false);
  EXPECT_LT((lin.force - K * u).norm(), 1e-9 * (K * u).norm());
  EXPECT_NEAR(lin.energy, 0.5 * u.dot(K * u), 1e-12 * lin.energy);
  testing::expect_invalid(
      [&] {
        compute_body_response(mesh, kMaterial, MaterialModel::kLinear, Eigen::VectorXd(3), false);
      },
      {"compute_body_response", "24"});
  EXPECT_STREQ(to_string(MaterialModel::kNeoHookean), "neo-hookean");
}

}  // namespace
}  // namespace softgrasp::fem
