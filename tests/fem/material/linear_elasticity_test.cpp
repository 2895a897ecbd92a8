#include "softgrasp/fem/material/linear_elasticity.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <limits>
#include <random>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

using testing::expect_invalid;

const ElasticMaterial kRubber{1.0e6, 0.3};

Eigen::Matrix<double, 4, 3> random_tet(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<double, 4, 3> x;
  do {
    for (int a = 0; a < 4; ++a) x.row(a) << u(rng), u(rng), u(rng);
  } while (signed_tet_volume(x.row(0), x.row(1), x.row(2), x.row(3)) < 0.05);
  return x;
}

// Six rigid motions (3 translations, 3 infinitesimal rotations) of the points x as 3N vectors.
Eigen::MatrixXd rigid_motions(const Eigen::MatrixXd& x) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(3 * n, 6);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3 p = x.row(i).transpose();
    for (int k = 0; k < 3; ++k) {
      r(3 * i + k, k) = 1.0;
      r.block<3, 1>(3 * i, 3 + k) = Vec3::Unit(k).cross(p);
    }
  }
  return r;
}

TEST(FemLinearElasticity, ValidatesMaterial) {
  expect_invalid(
      [] {
        validate(ElasticMaterial{0.0, 0.3}, "finger");
      },
      {"finger/youngs_modulus", "> 0", "got 0"});
  expect_invalid([] { validate(ElasticMaterial{-1.0, 0.3}); }, {"youngs_modulus", "-1"});
  expect_invalid(
      [] {
        validate(ElasticMaterial{1e6, 0.5});
      },
      {"poissons_ratio", "(-1, 0.5)", "0.5"});
  expect_invalid([] { validate(ElasticMaterial{1e6, -1.0}); }, {"poissons_ratio", "-1"});
  expect_invalid(
      [] {
        validate(ElasticMaterial{1e6, std::numeric_limits<double>::quiet_NaN()});
      },
      {"poissons_ratio", "nan"});
  EXPECT_NO_THROW(validate(ElasticMaterial{1e6, 0.49}));
  EXPECT_NO_THROW(validate(ElasticMaterial{1e6, -0.9}));
}

TEST(FemLinearElasticity, LameConstants) {
  EXPECT_NEAR(kRubber.shear_modulus(), 1e6 / 2.6, 1e-6);
  EXPECT_NEAR(kRubber.lame_lambda(), 0.3e6 / (1.3 * 0.4), 1e-6);
  EXPECT_NEAR(kRubber.plane_strain_modulus(), 1e6 / 0.91, 1e-6);
}

TEST(FemLinearElasticity, ElementStiffnessIsSymmetricPsdWithRigidNullSpace) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<double, 4, 3> x = random_tet(rng);
    const Eigen::Matrix<double, 12, 12> K = tet_stiffness(x, kRubber);
    const double scale = K.norm();
    // symmetric to round-off
    EXPECT_LT((K - K.transpose()).norm(), 1e-13 * scale);
    // exactly six zero eigenvalues (the rigid motions), the other six positive
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>> eig(K);
    for (int k = 0; k < 6; ++k) EXPECT_LT(std::abs(eig.eigenvalues()(k)), 1e-10 * scale);
    for (int k = 6; k < 12; ++k) EXPECT_GT(eig.eigenvalues()(k), 1e-6 * scale);
    const Eigen::MatrixXd R = rigid_motions(x);
    EXPECT_LT((K * R).norm(), 1e-10 * scale * R.norm());
  }
}

TEST(FemLinearElasticity, GlobalStiffnessHasRigidNullSpaceAndZeroForceAtRest) {
  SphereFingertipOptions o;
  o.radius = 0.01;
  o.contact_radius = 0.004;
  o.elements_across_contact = 2;
  const TetMesh mesh = make_sphere_fingertip(o);
  const Eigen::SparseMatrix<double> K = assemble_stiffness(mesh, kRubber);
  ASSERT_EQ(K.rows(), 3 * mesh.num_nodes());
  const Eigen::SparseMatrix<double> Kt = K.transpose();
  EXPECT_LT((K - Kt).norm(), 1e-12 * K.norm());
  // zero displacement, zero force; rigid motions produce no force
  EXPECT_EQ((K * Eigen::VectorXd::Zero(K.cols())).norm(), 0.0);
  const Eigen::MatrixXd R = rigid_motions(mesh.nodes());
  const Eigen::MatrixXd KR = K * R;
  EXPECT_LT(KR.norm(), 1e-9 * K.norm() * R.norm());
  // positive on a non-rigid field (a uniaxial stretch)
  Eigen::VectorXd u = Eigen::VectorXd::Zero(K.cols());
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) u(3 * i) = 1e-3 * mesh.nodes()(i, 0);
  EXPECT_GT(u.dot(K * u), 0.0);
}

TEST(FemLinearElasticity, PatchTestLinearFieldGivesExactUniformStress) {
  // u = ε x with a uniform strain: every tet has σ = λ tr(ε) I + 2μ ε exactly
  const TetMesh cube = testing::unit_cube();
  Eigen::Matrix3d eps;
  eps << 1e-3, 2e-4, 0, 2e-4, -5e-4, 1e-4, 0, 1e-4, 3e-4;
  PointMatrix u(cube.num_nodes(), 3);
  for (Eigen::Index i = 0; i < cube.num_nodes(); ++i) {
    u.row(i) = (eps * cube.nodes().row(i).transpose()).transpose();
  }
  const auto stress = tet_stresses(cube, kRubber, u);
  const Eigen::Matrix3d sigma = kRubber.lame_lambda() * eps.trace() * Eigen::Matrix3d::Identity() +
                                2.0 * kRubber.shear_modulus() * eps;
  for (Eigen::Index t = 0; t < stress.rows(); ++t) {
    EXPECT_NEAR(stress(t, 0), sigma(0, 0), 1e-6);
    EXPECT_NEAR(stress(t, 1), sigma(1, 1), 1e-6);
    EXPECT_NEAR(stress(t, 2), sigma(2, 2), 1e-6);
    EXPECT_NEAR(stress(t, 3), sigma(1, 2), 1e-6);
    EXPECT_NEAR(stress(t, 4), sigma(0, 2), 1e-6);
    EXPECT_NEAR(stress(t, 5), sigma(0, 1), 1e-6);
  }
  // von Mises of pure shear τ is √3 τ
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> shear(1, 6);
  shear << 0, 0, 0, 0, 0, 2.0;
  EXPECT_NEAR(von_mises(shear)(0), 2.0 * std::sqrt(3.0), 1e-12);
  // the energy ½uᵀKu equals the strain energy V σ:ε/2 of the uniform field
  Eigen::VectorXd uf(3 * cube.num_nodes());
  for (Eigen::Index i = 0; i < cube.num_nodes(); ++i) uf.segment<3>(3 * i) = u.row(i).transpose();
  const double energy = 0.5 * uf.dot(assemble_stiffness(cube, kRubber) * uf);
  EXPECT_NEAR(energy, 0.5 * (sigma.array() * eps.array()).sum(), 1e-9 * energy);
}

}  // namespace
}  // namespace softgrasp::fem
