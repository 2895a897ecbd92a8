// Limit surface of a contact patch (friction.hpp): the least-squares ellipsoid through
// (f_t1, f_t2, τ) samples and the pure-torsion COR, against analytic pressure distributions on a
// disk (uniform: τ_max = 2/3 μFa; Hertz: 3π/16 μFa, REFERENCES §3).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <vector>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/friction/friction.hpp"

namespace softgrasp::fem {
namespace {

constexpr double kA = 0.001;  // disk radius a (m)
constexpr double kMu = 0.5;

// A one-layer slab whose bottom nodes form an N×N grid over [−1.2a, 1.2a]², with a converged
// synthetic "solution": zero displacement and nodal forces λ_i = ∫ p dA over the node's square
// cell ∩ the disk r ≤ a (16×16 midpoint sub-samples per cell), so Σλ_i and Σλ_i|r_i| are
// quadratures of ∫p dA and ∫p r dA with O(h²) error away from the edge.
struct SyntheticPatch {
  TetMesh mesh;
  PlaneContactResult result;
};

SyntheticPatch make_patch(const std::function<double(double, double)>& pressure, int N = 41) {
  const double half = 1.2 * kA, h = 2 * half / (N - 1);
  const auto id = [&](int i, int j, int k) { return i + N * (j + N * k); };
  std::vector<double> xs(static_cast<std::size_t>(N));
  for (int i = 0; i < N; ++i) xs[static_cast<std::size_t>(i)] = -half + h * i;
  SyntheticPatch s{
      testing::kuhn_grid(xs, xs, {0.0, h}, [](int, int, int k) { return k == 1; }), {}};
  const PointMatrix& nodes = s.mesh.nodes();
  PlaneContactResult& r = s.result;
  r.status = SolveStatus::kConverged;
  r.displacement = PointMatrix::Zero(nodes.rows(), 3);
  r.traction = Eigen::VectorXd::Zero(nodes.rows());
  constexpr int kSub = 16;
  Vec3 moment = Vec3::Zero();
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < N; ++i) {
      double f = 0.0;
      for (int b = 0; b < kSub; ++b) {
        for (int a = 0; a < kSub; ++a) {
          const double x = nodes(id(i, j, 0), 0) + h * ((a + 0.5) / kSub - 0.5);
          const double y = nodes(id(i, j, 0), 1) + h * ((b + 0.5) / kSub - 0.5);
          if (x * x + y * y < kA * kA) f += pressure(x, y) * h * h / (kSub * kSub);
        }
      }
      if (f > 0.0) {
        r.traction(id(i, j, 0)) = f;
        r.patch.nodes.push_back(id(i, j, 0));
        moment += f * nodes.row(id(i, j, 0)).transpose();
      }
    }
  }
  r.patch.normal_force = r.traction.sum();
  r.patch.pressure_center = moment / r.patch.normal_force;
  r.patch.tangent1 = Vec3::UnitX();
  r.patch.tangent2 = Vec3::UnitY();
  r.patch.contact_radius = kA;
  return s;
}

double uniform(double, double) { return 1e5; }
double hertz(double x, double y) {
  return 1e5 * std::sqrt(std::max(0.0, 1 - (x * x + y * y) / (kA * kA)));
}

// Rotation about the COP of a disk: τ = k μ F a with k = 2/3 (uniform) and 3π/16 (Hertz). The
// quadrature errs by O(h²) plus the staircase of the cell ∩ disk sub-sampling (h/16 at the
// edge): measured below 0.1 %; checked to 0.3 %.
TEST(FemLimitSurface, TorqueAboutTheCopOfADisk) {
  for (const auto& [p, k] :
       {std::pair{&uniform, 2.0 / 3.0}, std::pair{&hertz, 3 * std::numbers::pi / 16}}) {
    const SyntheticPatch s = make_patch(p);
    const double F = s.result.patch.normal_force;
    const FrictionSample c =
        compute_rotation_friction(s.mesh, s.result, s.result.patch.pressure_center, kMu);
    EXPECT_NEAR(c.torque / (k * kMu * F * kA), 1.0, 3e-3);
    EXPECT_LT(std::hypot(c.force_t1, c.force_t2), 1e-12 * kMu * F);  // symmetric
    // pure torsion: the COP already has f_t = 0
    const PureTorsion pt = compute_pure_torsion(s.mesh, s.result, kMu);
    EXPECT_TRUE(pt.converged);
    EXPECT_EQ(pt.iterations, 0);
    EXPECT_NEAR(pt.torque, c.torque, 1e-15);
  }
}

// The ellipsoid through CORs at 0.25…16 a in 8 directions, uniform and Hertz disks. The exact
// limit curve lies inside the ellipse by up to 6.6 % (uniform) and 6.0 % (Hertz) (REFERENCES
// §3), so the radial residuals stay below 7 %; the fitted torque at f_t = 0 is within that of
// the exact τ_max (the ellipsoid is a compromise through all samples: measured −3.1 % uniform,
// −3.3 % Hertz, radial residuals rms 1.9 %, max 3.4 %), and a
// symmetric patch has its largest torque at f_t = 0.
TEST(FemLimitSurface, EllipsoidFitOfDisks) {
  for (const auto& [p, k] :
       {std::pair{&uniform, 2.0 / 3.0}, std::pair{&hertz, 3 * std::numbers::pi / 16}}) {
    const SyntheticPatch s = make_patch(p);
    const double F = s.result.patch.normal_force;
    const std::vector<FrictionSample> samples =
        sample_limit_surface(s.mesh, s.result, limit_surface_centers(s.result, kA), kMu);
    ASSERT_EQ(samples.size(), 49u);
    // a COR 16 a away: nearly pure sliding, |f_t| → μF (the torque about the COP → 0)
    EXPECT_NEAR(std::hypot(samples.back().force_t1, samples.back().force_t2) / (kMu * F), 1.0,
                2e-3);
    const LimitSurfaceEllipsoid e = fit_limit_surface(samples);
    ASSERT_TRUE(e.positive_definite);
    EXPECT_LT(e.max_residual, 0.07);
    EXPECT_GT(e.rms_residual, 0.0);
    EXPECT_NEAR(e.torque_at_zero_force / (k * kMu * F * kA), 1.0, 0.07);
    std::printf("k = %.4f: fitted torque at f = 0 %+.2f %%, rms residual %.3f, max %.3f\n", k,
                100 * (e.torque_at_zero_force / (k * kMu * F * kA) - 1), e.rms_residual,
                e.max_residual);
    EXPECT_NEAR(e.max_torque, e.torque_at_zero_force, 1e-3 * e.max_torque);
    EXPECT_LT(e.force_at_max_torque.norm(), 0.02 * kMu * F);
    // the force semi-axis is μF: the ellipsoid at τ = 0 along t1
    EXPECT_NEAR(e.force_scale / std::sqrt(e.shape(0, 0)) / (kMu * F), 1.0, 0.07);
  }
}

// A pressure growing along x, p = p0 (1 + 0.8 x/a): the COP moves to +x and rotation about the
// COP gives a net force; the pure-torsion COR sits elsewhere with f_t = 0 to 1e-10 μF, and the
// ellipsoid's largest torque is not at f_t = 0 (force–torque coupling), yet not below it.
TEST(FemLimitSurface, AsymmetricPatch) {
  const SyntheticPatch s = make_patch([](double x, double) { return 1e5 * (1.0 + 0.8 * x / kA); });
  const double F = s.result.patch.normal_force;
  const Vec3 cop = s.result.patch.pressure_center;
  EXPECT_GT(cop.x(), 0.1 * kA);
  const FrictionSample at_cop = compute_rotation_friction(s.mesh, s.result, cop, kMu);
  EXPECT_GT(std::abs(at_cop.force_t2), 0.01 * kMu * F);
  const PureTorsion pt = compute_pure_torsion(s.mesh, s.result, kMu);
  ASSERT_TRUE(pt.converged) << pt.force_residual;
  EXPECT_LE(pt.force_residual, 1e-10);
  EXPECT_GT(pt.iterations, 0);
  EXPECT_GT((pt.center_of_rotation - cop).norm(), 0.01 * kA);
  // brute force: f_t at the returned COR recomputed
  const FrictionSample check =
      compute_rotation_friction(s.mesh, s.result, pt.center_of_rotation, kMu);
  EXPECT_LT(std::hypot(check.force_t1, check.force_t2), 1e-9 * kMu * F);
  const LimitSurfaceEllipsoid e = fit_limit_surface(
      sample_limit_surface(s.mesh, s.result, limit_surface_centers(s.result, kA), kMu));
  ASSERT_TRUE(e.positive_definite);
  EXPECT_GE(e.max_torque, e.torque_at_zero_force);
  EXPECT_GT(e.force_at_max_torque.norm(), 1e-3 * kMu * F);
}

TEST(FemLimitSurface, Rejections) {
  const SyntheticPatch s = make_patch(&uniform, 11);
  EXPECT_THROW(limit_surface_centers(s.result, 0.0), InvalidInput);
  EXPECT_THROW(limit_surface_centers(s.result, kA, {}), InvalidInput);
  EXPECT_THROW(limit_surface_centers(s.result, kA, {1.0, -1.0}), InvalidInput);
  EXPECT_THROW(limit_surface_centers(s.result, kA, {1.0}, 0), InvalidInput);
  const auto samples =
      sample_limit_surface(s.mesh, s.result, limit_surface_centers(s.result, kA), kMu);
  EXPECT_THROW(fit_limit_surface({samples.begin(), samples.begin() + 5}), InvalidInput);
  // seven samples along one COR ray span too few directions
  const auto ray = sample_limit_surface(
      s.mesh, s.result, limit_surface_centers(s.result, kA, {0.5, 1, 2, 3, 4, 5, 6}, 1), kMu);
  try {
    fit_limit_surface(ray);
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("determine only"), std::string::npos) << e.what();
  }
  auto bad = samples;
  bad[3].torque = std::nan("");
  EXPECT_THROW(fit_limit_surface(bad), InvalidInput);
  EXPECT_THROW(compute_pure_torsion(s.mesh, s.result, kMu, 0), InvalidInput);
  EXPECT_THROW(compute_pure_torsion(s.mesh, s.result, kMu, 10, 0.0), InvalidInput);
  PlaneContactResult failed = s.result;
  failed.status = SolveStatus::kMaxIterations;
  EXPECT_THROW(compute_pure_torsion(s.mesh, failed, kMu), InvalidInput);
  EXPECT_THROW(limit_surface_centers(failed, kA), InvalidInput);
}

}  // namespace
}  // namespace softgrasp::fem
